"""`reckon identify derivatives --db --pass` on a session database a headless
station pass wrote (issue 18 item 1): the Utility UAV flown by a crossover
pilot model on task 1A is identified from its recorded frames within a few
percent of the catalogue's derivatives, with the downlink delay found as the
input delay; --plot draws the overlays; bad --pass and an n_z request are
refused naming the field.

Usage: identify_from_session.py RECKON_STATION RECKON DATA_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
import contract  # noqa: E402
from contract import fail, run_json, expect_error  # noqa: E402

STATION, RECKON, DATA = sys.argv[1:4]
contract.RECKON = RECKON
tmp = tempfile.mkdtemp(prefix="identify-session-")
DEG = math.pi / 180
db = os.path.join(tmp, "pass.db")
p = subprocess.run([STATION, "--headless", "--aircraft", "utility-uav", "--pilot", "crossover", "--task", "1A",
                    "--delay", "0", "--passes", "1", "--db", db, "--seed", "7", "--json"],
                   capture_output=True, text=True, timeout=300)
if p.returncode != 0:
    fail(f"reckon-station --headless: exit {p.returncode}: {p.stderr.strip()[-300:]}")
else:
    truth = {"CL_alpha": 0.088 / DEG, "Cm_q": -24.0, "Cm_delta_e": -0.018 / DEG}  # data/aircraft/utility-uav.toml
    plots = os.path.join(tmp, "plots")
    d = run_json("identify", "derivatives", "--db", db, "--pass", "1", "--aircraft", "utility-uav", "--plot", plots)
    if d:
        by = {q["name"]: q for q in d["parameters"]}
        for name, want in truth.items():
            if abs(by[name]["value"] - want) > 0.05 * abs(want):
                fail(f"--db: {name} {by[name]['value']} vs the catalogue's {want}")
        if not by["input_delay"]["estimated"]:
            fail("--db: input_delay not estimated by default")
        # The station's default link: the telemetry shown is the downlink delay old.
        if not 0.0 < by["input_delay"]["value"] < 0.2:
            fail(f"--db: input_delay {by['input_delay']['value']}")
        if d.get("source") != {"db": db, "pass": 1} or d["samples"] != 45 * 30 + 1:
            fail(f"--db: source {d.get('source')}, samples {d['samples']}")
        if "nz_g" in d["residual_rms"] or "nz_bias" in by:
            fail("--db: n_z reported though the station does not record it")
        for f in ("identification.svg", "identification.png"):
            if not os.path.getsize(os.path.join(plots, f)) > 1000:
                fail(f"--db --plot: {f} missing or empty")
    args = ["identify", "derivatives", "--db", db, "--aircraft", "utility-uav"]
    expect_error(args + ["--pass", "9"], "pass = 9", "no such pass", "its passes: 1")
    expect_error(args + ["--pass", "1", "--estimate", "default,nz_bias"], "nz_g", "not recorded")
    for extra, code in (["--pass", "9"], 2), (["--pass", "1", "--estimate", "nz_bias"], 2):
        r = subprocess.run([RECKON, *args, *extra], capture_output=True, text=True, timeout=300)
        if r.returncode != code:
            fail(f"{' '.join(extra)}: exit {r.returncode}, expected {code}")

contract.finish("identify_from_session")
