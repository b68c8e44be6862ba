#!/usr/bin/env python3
"""Inputs for identification in experiment files (issue 18 item 2): `reckon
simulate` of an experiment with [input] (a doublet or a 3-2-1-1 flown open
loop) writes a CSV that `reckon identify derivatives --data` identifies,
giving back the catalogue UAV's derivatives to solver tolerance (no noise,
no turbulence); the CSV's elevator column is the input; bad [input] keys are
one error line naming the key and the value. Usage:
identification_input_contracts.py RECKON EXAMPLES_DIR"""
import csv
import math
import os
import sys
import tempfile

import contract
from contract import fail, run, run_json, expect_error

contract.RECKON = sys.argv[1]
EXAMPLE = os.path.join(sys.argv[2], "identification", "doublet.toml")
DEG = math.pi / 180
truth = {"CL_alpha": 0.088 / DEG, "CL_delta_e": 0.0031 / DEG, "Cm_alpha": 0.0005 / DEG, "Cm_q": -24.0,
         "Cm_delta_e": -0.018 / DEG}  # data/aircraft/utility-uav.toml
DEADBAND_DEG = 0.25  # data/aircraft/utility-uav.toml elevator_deadband_deg (the example keeps it)
tmp = tempfile.mkdtemp(prefix="identification_input_contracts_")


def check(cond, what):
    if not cond:
        fail(what)


def pulses(kind, amp, width, start, t):
    """The generator, written again here: +/- amp over 1,1 or 3,2,1,1 widths."""
    edge, sign = start, 1.0
    if t < edge:
        return 0.0
    for w in ([1, 1] if kind == "doublet" else [3, 2, 1, 1]):
        edge += w * width
        if t < edge:
            return sign * amp
        sign = -sign
    return 0.0


with open(EXAMPLE) as f:
    example = f.read()
variants = {"doublet": example,
            "3211": example.replace('kind = "doublet"', 'kind = "3211"').replace("pulse_s = 0.3", "pulse_s = 0.25")}
for kind, text in variants.items():
    exp = os.path.join(tmp, f"{kind}.toml")
    with open(exp, "w") as f:
        f.write(text)
    out = os.path.join(tmp, f"{kind}.csv")
    run("simulate", exp, "--csv", out)
    if not os.path.exists(out):
        continue
    with open(out) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    # The elevator is the input 150 ms (the uplink) later, recorded one stick sample after it
    # acts, through the dead zone.
    width = 0.3 if kind == "doublet" else 0.25
    bad = [r["t_s"] for r in rows
           if abs(float(r["elevator_deg"]) - pulses(kind, 2.0 - DEADBAND_DEG, width, 1.0 + 0.150 + 1 / 120,
                                                    float(r["t_s"]))) > 1e-9
           and min(abs(float(r["t_s"]) - e) for e in [1.0 + 0.150 + 1 / 120 + width * n for n in range(8)]) > 1e-6]
    check(not bad, f"{kind}: elevator_deg differs from the input at t = {bad[:5]}")
    d = run_json("identify", "derivatives", "--data", out, "--aircraft", "utility-uav", "--estimate", "default,input_delay")
    if d:
        by = {p["name"]: p for p in d["parameters"]}
        for name, want in truth.items():
            check(abs(by[name]["value"] - want) <= 1e-6 * abs(want), f"{kind}: {name} {by[name]['value']} vs {want}")
        check(abs(by["input_delay"]["value"] + 1 / 120) < 1e-8, f"{kind}: input_delay {by['input_delay']['value']}")
        check(d["converged"] is True and d["residual_rms"]["q_deg_s"] < 1e-6, f"{kind}: {d['residual_rms']}")

# Refusals name the key and the value.
for old, new, field, value in [("amplitude_deg = 2 ", "amplitude_deg = 45 ", "input.amplitude_deg", "45"),
                               ("amplitude_deg = 2 ", "amplitude_deg = 0 ", "input.amplitude_deg", "0"),
                               ("pulse_s = 0.3", "pulse_s = 0", "input.pulse_s", "0"),
                               ('kind = "doublet"', 'kind = "chirp"', "input.kind", "chirp")]:
    bad_file = os.path.join(tmp, "bad.toml")
    with open(bad_file, "w") as f:
        f.write(example.replace(old, new))
    expect_error(["simulate", bad_file], field, value)
with open(os.path.join(tmp, "pilot.toml"), "w") as f:
    f.write(example + '\n[pilot]\nmodel = "crossover"\n')
expect_error(["simulate", os.path.join(tmp, "pilot.toml")], "pilot", "[input]")

contract.finish("identification_input_contracts")
