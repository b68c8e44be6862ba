#!/usr/bin/env python3
"""Command-line contracts of `reckon`: one JSON document on stdout with --json,
the keys the issues name, and one clear error line (field and value) with a
non-zero exit on bad input. Usage: cli_contracts.py /path/to/reckon /path/to/data"""
import json
import math
import os
import sys
import tempfile

import contract
from contract import failures, fail, run, run_json, expect_error, close

contract.RECKON = RECKON = sys.argv[1]
contract.TIMEOUT_S = 120
DATA = sys.argv[2]  # the repository data folder


# model list / show
doc = run_json("model", "list")
names = [a["name"] for a in doc.get("aircraft", [])]
for n in ["utility-uav", "f8-dfbw-landing", "f8-dfbw-formation", "vra-75", "vra-86", "vra-105", "vra-105-15k"]:
    if n not in names:
        failures.append(f"model list lacks {n}")

doc = run_json("model", "show", "--aircraft", "utility-uav")
for key in ["name", "states", "A", "B", "C", "D", "literal_factors", "poles"]:
    if key not in doc:
        failures.append(f"model show lacks key {key}")
lf = doc.get("literal_factors") or {}
for key in ["omega_sp_rad_s", "zeta_sp", "T_theta2_s", "K_theta"]:
    if key not in lf:
        failures.append(f"model show literal_factors lacks {key}")
if not close(doc.get("delay_s", -1), 0.183):
    failures.append(f"utility-uav delay_s {doc.get('delay_s')} != 0.183")

with tempfile.TemporaryDirectory() as tmp:
    def write(name, text):
        return contract.write_file(tmp, name, text)

    # A first-order lag 2/(s+2) with 0.1 s of its own delay.
    lag = write("lag.json", json.dumps({"name": "lag", "A": [[-2]], "B": [[2]], "C": [[1]], "D": [[0]],
                                        "input": "elevator_deg", "output": "theta_deg", "delay_s": 0.1}))
    doc = run_json("freq", "--model", lag, "--delay", "0.2", "--w", "1,2,10")
    for key in ["w_rad_s", "mag_db", "phase_deg", "delay_s", "total_delay_s"]:
        if key not in doc:
            failures.append(f"freq lacks {key}")
    if doc:
        for w, m, ph in zip(doc["w_rad_s"], doc["mag_db"], doc["phase_deg"]):
            if not close(m, -10 * math.log10(1 + w * w / 4)):
                failures.append(f"freq mag at {w}: {m}")
            if not close(ph, -math.degrees(math.atan(w / 2)) - math.degrees(w * 0.3)):
                failures.append(f"freq phase at {w}: {ph}")
        if not close(doc["total_delay_s"], 0.3) or not close(doc["delay_s"], 0.2):
            failures.append("freq delay keys wrong")

    doc = run_json("predictor", "--model", lag, "--delay", "0.2")
    if doc and not close(doc["phi"][0][0], math.exp(-0.6)):
        failures.append(f"predictor phi {doc['phi']}")
    if doc and not close(doc["gamma"][0][0], 1 - math.exp(-0.6)):
        failures.append(f"predictor gamma {doc['gamma']}")

    doc = run_json("lti", "c2d", "--model", lag, "--rate", "10")
    if doc and not close(doc["Ad"][0][0], math.exp(-0.2)):
        failures.append(f"c2d Ad {doc['Ad']}")
    for key in ["Ad", "Bd", "Cd", "Dd"]:
        if key not in doc:
            failures.append(f"c2d lacks {key}")

    doc = run_json("lti", "kalman", "--model", lag, "--measure", "all", "--q", "1", "--r", "1")
    # p' = -4p + 4q - p^2/r = 0 -> p = -2 + sqrt(8)
    if doc and not close(doc["P"][0][0], -2 + math.sqrt(8)):
        failures.append(f"kalman P {doc['P']}")

    doc = run_json("lti", "step", "--model", lag, "--t", "0,0.1,0.5,1")
    if doc:
        want = [0 if t < 0.1 else 1 - math.exp(-2 * (t - 0.1)) for t in [0, 0.1, 0.5, 1]]
        if any(not close(a, b) for a, b in zip(doc["y"], want)):
            failures.append(f"step y {doc['y']} != {want}")
        for key in ["t_s", "y", "effective_delay_s"]:
            if key not in doc:
                failures.append(f"step lacks {key}")

    # Bad input: one line naming the field and value, non-zero exit, never a crash.
    bad_json = write("bad.json", '{"A": [[1, 2], [3]], "B": [[1],[1]], "C": [[1, 0]]}')
    expect_error(["model", "show", "--model", bad_json, "--json"], "A[1]")
    mismatch = write("mismatch.json", '{"A": [[1, 2], [3, 4]], "B": [[1]], "C": [[1, 0]], "D": [[0]]}')
    expect_error(["freq", "--model", mismatch, "--w", "1", "--json"], "B = 1x1")
    expect_error(["freq", "--model", write("trunc.json", '{"A": [[1'), "--w", "1"], "malformed JSON")
    expect_error(["freq", "--model", write("nan.json", '{"A": [[NaN]], "B": [[1]], "C": [[1]]}'), "--w", "1"], "malformed JSON")
    expect_error(["freq", "--model", write("null.json", '{"A": [[null]], "B": [[1]], "C": [[1]]}'), "--w", "1"], "A[0][0]")
    expect_error(["freq", "--model", write("neg.json", '{"A": [[-1]], "B": [[1]], "C": [[1]], "delay_s": -0.5}'), "--w", "1"],
                 "delay_s", "-0.5")
    expect_error(["freq", "--model", lag, "--delay", "-0.1", "--w", "1"], "--delay", "-0.1")
    expect_error(["freq", "--model", lag, "--delay", "nan", "--w", "1"], "--delay")
    expect_error(["freq", "--model", lag, "--w", "1,abc"], "--w", "abc")
    expect_error(["freq", "--model", lag, "--w", "2,1"], "w_rad_s")
    expect_error(["lti", "c2d", "--model", lag, "--rate", "0"], "--rate", "0")
    expect_error(["lti", "kalman", "--model", lag, "--q", "1", "--r", "1,2"], "--r")
    expect_error(["lti", "kalman", "--model", lag, "--measure", "alpha", "--q", "1", "--r", "1"], "--measure", "alpha")
    expect_error(["model", "show", "--aircraft", "no-such-plane"], "no-such-plane", "utility-uav")
    expect_error(["model", "show", "--model", os.path.join(tmp, "missing.json")], "missing.json")
    expect_error(["model", "show"], "--aircraft")
    toml_bad = write("bad.toml", 'name = "x"\n[mass\nmass_slug = 1\n')
    expect_error(["model", "show", "--model", toml_bad], "bad.toml")
    uav = open(os.path.join(DATA, "aircraft", "utility-uav.toml")).read()
    expect_error(["model", "show", "--model", write("zero_mass.toml", uav.replace("mass_slug = 1.426", "mass_slug = 0"))],
                 "mass", "0")
    expect_error(["model", "show", "--model", write("zero_iyy.toml", uav.replace("Iyy_slug_ft2 = 5.25", "Iyy_slug_ft2 = 0"))],
                 "Iyy", "0")
    expect_error(["model", "show", "--model", write("neg_delay.toml", uav.replace("delay_s = 0.183", "delay_s = -0.183"))],
                 "delay_s", "-0.183")
    expect_error(["model", "show", "--model", write("nan.toml", uav.replace("Cm_q_per_rad = -24.0", "Cm_q_per_rad = nan"))],
                 "Cm_q")

contract.finish("cli_contracts")
