#!/usr/bin/env python3
"""Command-line contracts of the sim commands (issue 5): `reckon simulate`,
`reckon sweep` (+ shards and merge), `reckon reproduce sim`. One JSON
document on stdout with --json carrying the issue's keys, --csv columns,
reproducibility, and one error line naming the field with a non-zero exit on
bad input. Few, short runs. Usage: sim_contracts.py /path/to/reckon /path/to/data"""
import csv
import math
import os
import sys
import tempfile

import contract
from contract import failures, fail, run, run_json, expect_error, close

contract.RECKON = RECKON = sys.argv[1]
DATA = sys.argv[2]


def check_summary(doc, key, where):
    s = doc.get(key)
    if not isinstance(s, dict):
        failures.append(f"{where}: lacks {key}")
        return
    for k in ["mean", "std", "ci90"]:
        if not isinstance(s.get(k), (int, float)) or not math.isfinite(s[k]):
            failures.append(f"{where}: {key}.{k} = {s.get(k)!r}")
    if s.get("std", -1) < 0 or s.get("ci90", -1) < 0 or s.get("mean", -1) <= 0:
        failures.append(f"{where}: {key} = {s}")


EXPERIMENT = """name = "contract"
aircraft = "utility-uav"
seed = 7
runs = 3
duration_s = 8
[delays]
additional_ms = 33
[pilot]
model = "crossover"
omega_c_rad_s = 1.5
delay_s = 0.25
[task]
name = "mil1797a-1a"
[turbulence]
model = "von_karman_5_1"
sigma_w_ft_s = 1.0
[gust]
peak_ft_s = 4
start_s = 3
"""

with tempfile.TemporaryDirectory() as tmp:
    def write(name, text):
        return contract.write_file(tmp, name, text)

    exp = write("exp.toml", EXPERIMENT)

    # simulate --json: the keys.
    doc = run_json("simulate", exp, "--threads", "2")
    if doc.get("runs") != 3:
        failures.append(f"simulate runs = {doc.get('runs')!r}, file says 3")
    check_summary(doc, "rmste_deg", "simulate")
    check_summary(doc, "rmsde_deg", "simulate")
    for k in ["pct_desired", "pct_adequate"]:
        v = doc.get(k)
        if not isinstance(v, (int, float)) or not 0 <= v <= 100:
            failures.append(f"simulate {k} = {v!r}")
    if doc and doc["pct_adequate"] < doc["pct_desired"]:
        failures.append("simulate: adequate band (10 mil) holds fewer samples than desired (5 mil)")
    if not isinstance(doc.get("pio_runs"), int) or not 0 <= doc["pio_runs"] <= 3:
        failures.append(f"simulate pio_runs = {doc.get('pio_runs')!r}")
    if doc and not close(doc.get("total_delay_s", 0), 0.183 + 1 / 30, 1e-12):
        failures.append(f"simulate total_delay_s {doc.get('total_delay_s')} != 0.183 + one frame")

    # Same seed, same output; another seed, another one.
    a = run("simulate", exp, "--json", "--threads", "1").stdout
    b = run("simulate", exp, "--json", "--threads", "2").stdout
    c = run("simulate", exp, "--json", "--seed", "8").stdout
    if a != b:
        failures.append("simulate: same seed gives different output with 1 and 2 threads")
    if a == c:
        failures.append("simulate: --seed 8 gives the same output as seed 7")

    # --csv: the first run's time history; RMSDE recomputed from its columns.
    csv_path = os.path.join(tmp, "run1.csv")
    one = run_json("simulate", exp, "--runs", "1", "--csv", csv_path)
    with open(csv_path) as f:
        lines = [l for l in f if not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    want = ["t_s", "theta_T_deg", "theta_D_deg", "theta_pred_deg", "stick", "elevator_deg", "gust_ft_s"]
    header = list(rows[0].keys()) if rows else []
    if header[:len(want)] != want:
        failures.append(f"--csv columns {header} do not start with {want}")
    if len(rows) != 8 * 120 + 1:
        failures.append(f"--csv has {len(rows)} rows, expected 961 (8 s at 120 Hz)")
    elif rows:
        dt = float(rows[1]["t_s"]) - float(rows[0]["t_s"])
        if not close(dt, 1 / 120, 1e-9):
            failures.append(f"--csv time step {dt}")
        e2 = [(float(r["theta_T_deg"]) - float(r["theta_pred_deg"])) ** 2 for r in rows]
        rmsde = math.sqrt(sum(e2) / len(e2))
        if one and not close(rmsde, one["rmsde_deg"]["mean"], 1e-7):
            failures.append(f"RMSDE from --csv {rmsde} != simulate's {one['rmsde_deg']['mean']}")
        if max(abs(float(r["gust_ft_s"])) for r in rows) < 1.0:
            failures.append("--csv gust column shows no 4 ft/s gust")

    # sweep: a grid, shards, merge.
    full = run_json("sweep", exp, "--delays", "0:0.0666:0.0333", "--runs", "2")
    pts = full.get("points", [])
    if [p.get("index") for p in pts] != [0, 1, 2]:
        failures.append(f"sweep indices {[p.get('index') for p in pts]}")
    for p, d in zip(pts, [0.0, 0.0333, 0.0666]):
        if not close(p.get("additional_delay_s", -1), d, 1e-9):
            failures.append(f"sweep point {p.get('index')} delay {p.get('additional_delay_s')} != {d}")
        check_summary(p, "rmste_deg", f"sweep point {p.get('index')}")
        for k in ["pct_desired", "pct_adequate", "pio_runs"]:
            if k not in p:
                failures.append(f"sweep point lacks {k}")
    shards = []
    for i in range(2):
        s = run("sweep", exp, "--delays", "0:0.0666:0.0333", "--runs", "2", "--shard", f"{i}/2", "--json").stdout
        shards.append(write(f"s{i}.json", s))
    merged = run_json("sweep", "merge", *shards)
    if merged.get("points") != pts:
        failures.append("sweep merge of 2 shards differs from the unsharded sweep")
    if merged.get("complete") is not True or merged.get("missing_points") != []:
        failures.append(f"sweep merge: complete {merged.get('complete')}, missing {merged.get('missing_points')}")
    part = run_json("sweep", "merge", shards[0])
    if part.get("complete") is not False or part.get("missing_points") != [1]:
        failures.append(f"merge of shard 0 alone: complete {part.get('complete')}, missing {part.get('missing_points')}")

    # reproduce sim --json: the keys; published columns from the thesis table.
    rep = run_json("reproduce", "sim", "--runs", "2", "--no-extras")
    published = {}
    with open(os.path.join(DATA, "thesis", "t5_2_5_simulation_rms_error.csv")) as f:
        for r in csv.DictReader(f):
            published[(r["source_table"], int(r["additional_delay_ms"]))] = (float(r["rms_error_uncomp"]), float(r["rms_error_comp"]))
    feedbacks = sorted(v.get("feedback") for v in rep.get("variants", []))
    if feedbacks != sorted(["alpha_q", "alpha_q_theta", "theta_kalman", "alpha_q_theta_kalman"]):
        failures.append(f"reproduce sim feedbacks {feedbacks}")
    for v in rep.get("variants", []):
        if "name" not in v or len(v.get("points", [])) != 6:
            failures.append(f"reproduce sim variant {v.get('name')}: {len(v.get('points', []))} points")
        for p in v.get("points", []):
            for k in ["additional_delay_ms", "rms_uncompensated", "rms_compensated", "published_uncompensated", "published_compensated"]:
                if k not in p:
                    failures.append(f"reproduce sim point lacks {k}")
            pub = published.get((v.get("table"), int(p.get("additional_delay_ms", -1))))
            if pub and not (close(p["published_uncompensated"], pub[0]) and close(p["published_compensated"], pub[1])):
                failures.append(f"reproduce sim {v.get('table')} {p['additional_delay_ms']} ms published {p['published_uncompensated']}, {p['published_compensated']} != table {pub}")
            if not (p.get("rms_uncompensated", 0) > 0 and p.get("rms_compensated", 0) > 0):
                failures.append(f"reproduce sim {v.get('table')}: non-positive RMS {p}")
    pilot = rep.get("pilot", {})
    if "model" not in pilot or "gain" not in pilot or len(pilot.get("margins", [])) != 6:
        failures.append(f"reproduce sim pilot lacks model/gain/6 margins: {pilot}")
    if not rep.get("assumptions"):
        failures.append("reproduce sim: no assumptions")
    # With hq's Neal-Smith pilot (chosen on the 183 ms loop, fixed): its
    # numbers, its source, the margins at every delay, and the same pilot as
    # `reckon hq neal-smith` finds at 183 ms.
    rep_ns = run_json("reproduce", "sim", "--runs", "2", "--no-extras", "--pilot", "neal-smith")
    pn = rep_ns.get("pilot", {})
    hq0 = run_json("hq", "neal-smith", "--aircraft", "utility-uav")
    hq0_p = (hq0.get("points") or [hq0])[0] if hq0 else {}
    if pn.get("model") != "neal_smith" or len(pn.get("margins", [])) != 6 or "source" not in pn:
        failures.append(f"reproduce sim --pilot neal-smith: pilot {pn}")
    elif hq0_p.get("pilot_gain") and not close(pn["gain"], hq0_p["pilot_gain"], 1e-9):
        failures.append(f"reproduce sim --pilot neal-smith gain {pn['gain']} != hq neal-smith {hq0_p['pilot_gain']}")
    if any(a.startswith("pilot: McRuer") for a in rep_ns.get("assumptions", [])):
        failures.append("reproduce sim --pilot neal-smith still states the crossover pilot as an assumption")

    # The analysed pilots. Neal-Smith: the same pilot `reckon hq neal-smith` finds
    # for the loop (183 ms + one 33.3 ms frame), with its margins.
    ns = write("ns.toml", EXPERIMENT.replace('model = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25',
                                             'model = "neal_smith"\nfrom = "analysis"'))
    doc = run_json("simulate", ns, "--runs", "1")
    hq = run_json("hq", "neal-smith", "--aircraft", "utility-uav", "--delay", str(1 / 30))
    hq_p = (hq.get("points") or [hq])[0] if hq else {}
    p = doc.get("pilot", {})
    for k in ["gain", "lead_s", "lag_s", "delay_s", "fast_pole_rad_s", "gain_margin_db", "phase_margin_deg", "source"]:
        if k not in p:
            failures.append(f"simulate (neal_smith from analysis) pilot lacks {k}")
    if p and hq_p.get("pilot_gain") and not close(p["gain"], hq_p["pilot_gain"], 1e-9):
        failures.append(f"analysed Neal-Smith gain {p['gain']} != hq neal-smith {hq_p['pilot_gain']}")
    if p and hq_p.get("lead_s") and not close(p["lead_s"], hq_p["lead_s"], 1e-9):
        failures.append(f"analysed Neal-Smith lead {p['lead_s']} != hq neal-smith {hq_p['lead_s']}")
    sw = run_json("sweep", ns, "--delays", "0:0.0333:0.0333", "--runs", "1")
    gains = [q.get("pilot", {}).get("gain") for q in sw.get("points", [])]
    if len(gains) != 2 or None in gains or gains[0] == gains[1]:
        failures.append(f"sweep with an analysed pilot: per-point gains {gains} (chosen again per delay)")
    # OCM: its covariance prediction is reported beside the Monte Carlo.
    ocm = write("ocm.toml", EXPERIMENT.replace('model = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25', 'model = "ocm"'))
    doc = run_json("simulate", ocm, "--runs", "1")
    for k in ["predicted_rms_error_deg", "predicted_rms_stick", "phase_margin_deg", "command_rms_deg", "remnant", "source"]:
        if k not in doc.get("pilot", {}):
            failures.append(f"simulate (ocm) pilot lacks {k}")

    # The tf:/ss: compensator forms run in simulate too (issue 12: one grammar
    # for every command). A unity block is exactly the uncompensated run; a
    # lead block in front of the display changes it.
    plain = run_json("simulate", exp, "--runs", "1")
    unity = run_json("simulate", write("tf1.toml", EXPERIMENT + '[compensator]\nspec = "tf:num=1;den=1"\n'), "--runs", "1")
    lead = run_json("simulate", write("tflead.toml", EXPERIMENT + '[compensator]\nspec = "tf:num=0.5,1;den=0.1,1"\n'), "--runs", "1")
    if unity.get("compensator") != "tf:num=1;den=1":
        failures.append(f"simulate tf: canonical spec {unity.get('compensator')!r}")
    strip = lambda d: {k: v for k, v in d.items() if k not in ("compensator", "file")}
    if strip(unity) != strip(plain):
        diff = [k for k in set(unity) | set(plain) if unity.get(k) != plain.get(k)]
        failures.append(f"simulate with tf:num=1;den=1 differs from the uncompensated run in {sorted(diff)}")
    if lead and plain and strip(lead) == strip(plain):
        failures.append("simulate with a lead tf: block gives the uncompensated result")

    # Bad input: one line naming the field and value, non-zero exit.
    expect_error(["simulate", write("syntax.toml", "name = \n")], "syntax.toml:1")
    expect_error(["simulate", write("unknown.toml", EXPERIMENT.replace("runs = 3", "rnus = 3"))], "rnus")
    expect_error(["simulate", write("neg.toml", EXPERIMENT.replace("additional_ms = 33", "additional_ms = -5"))],
                 "delays.additional", "-0.005")
    expect_error(["simulate", write("gain.toml", EXPERIMENT.replace('model = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25',
                                                                     'model = "neal_smith"\nfrom = "analysis"\ngain = 2'))],
                 "pilot.gain", "2")
    expect_error(["simulate", write("ocmbad.toml", EXPERIMENT.replace('model = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25',
                                                                       'model = "ocm"\ndelay_s = -0.2'))],
                 "pilot.delay_s", "-0.2")
    expect_error(["simulate", write("from.toml", EXPERIMENT.replace('model = "crossover"', 'model = "crossover"\nfrom = "analysis"'))],
                 "pilot.from")
    expect_error(["simulate", os.path.join(tmp, "missing.toml")], "missing.toml")
    expect_error(["reproduce", "sim", "--pilot", "human"], "--pilot", "human")
    expect_error(["sweep", exp, "--delays", "0:x:0.1"], "--delays")
    expect_error(["sweep", exp, "--delays", "-0.1:0.1:0.1"], "--delays", "-0.1")
    expect_error(["sweep", exp], "--delays")
    expect_error(["sweep", exp, "--delays", "0:0.1:0.1", "--shard", "2/2"], "--shard", "2/2")
    expect_error(["sweep", exp, "--delays", "0:0.1:0.1", "--shard", "a/b"], "--shard", "a/b")
    other = run("sweep", exp, "--delays", "0:0.0666:0.0333", "--runs", "3", "--shard", "1/2", "--json").stdout
    expect_error(["sweep", "merge", shards[0], write("other.json", other)], "other.json")
    expect_error(["sweep", "merge", shards[0], shards[0]], "appears in two shards")

contract.finish("sim_contracts")
