#!/usr/bin/env python3
"""Command-line contracts of `reckon identify loes|derivatives|fly` (issue 18
items 3-5). LOES: a state-space JSON that is exactly of the LOES form plus a
pure delay (built here, in Python) is returned with its own parameters; the
F-8 DFBW modes report their equivalent delays with the mismatch flag
consistent with the limit. Derivatives: a noise-free doublet from `identify
fly` gives back the catalogue's stability derivatives; the keys of the
issue; --write-aircraft is a TOML (read with Python's tomllib) holding the
reported values that reckon reads back. Bad data: one error line naming the
column, exit 2. Usage: identify_contracts.py RECKON DATA_DIR"""
import csv
import json
import math
import os
import sys
import tempfile
import tomllib

import contract
from contract import failures, fail, run, run_json, expect_error

contract.RECKON = sys.argv[1]
DEG = math.pi / 180


def check(cond, what):
    if not cond:
        fail(what)


def expect_input_error(args, *must_contain):
    expect_error(args, *must_contain)
    p = run(*args, expect_ok=False)
    check(p.returncode == 2, f"{' '.join(args)}: exit {p.returncode}, expected 2")


tmp = tempfile.mkdtemp(prefix="identify_contracts_")

# --- LOES of a system exactly of the LOES form: theta/F = K (s + 1/T2) e^{-tau s} / (s (s^2 + 2 z w s + w^2))
K, T2, z, w, tau = 3.1, 0.9, 0.55, 3.7, 0.14
# Controllable canonical form of K s + K/T2 over s^3 + 2zw s^2 + w^2 s.
A = [[0, 1, 0], [0, 0, 1], [0, -w * w, -2 * z * w]]
B = [[0], [0], [1]]
C = [[K / T2, K, 0]]
model = {"name": "loes-exact", "A": A, "B": B, "C": C, "D": [[0]], "input": "stick", "output": "theta_rad",
         "delay_s": tau, "sign": "pilot"}
mfile = os.path.join(tmp, "loes.json")
with open(mfile, "w") as f:
    json.dump(model, f)
for form in ["theta", "q"]:
    d = run_json("identify", "loes", "--model", mfile, "--form", form)
    for key in ["omega_sp_rad_s", "zeta_sp", "T_theta2_s", "K", "tau_e_s", "mismatch"]:
        check(isinstance(d.get(key), (int, float)), f"loes {form}: {key} = {d.get(key)!r}")
    if d:
        for key, want in [("omega_sp_rad_s", w), ("zeta_sp", z), ("T_theta2_s", T2), ("K", K), ("tau_e_s", tau)]:
            check(abs(d[key] - want) <= 1e-6 * max(1, abs(want)), f"loes {form}: {key} = {d[key]}, built with {want}")
        check(d["mismatch"] < 1e-9, f"loes {form}: mismatch {d['mismatch']} of an exact LOES")
        check(d["form"] == form and d["mismatch_exceeds_limit"] is False, f"loes {form}: {d.get('form')}, flag")
        check(len(d["higher_order"]) == 20 and abs(d["higher_order"][0]["w_rad_s"] - 0.1) < 1e-12
              and abs(d["higher_order"][-1]["w_rad_s"] - 10) < 1e-9, "loes: not 20 points over 0.1-10 rad/s")
        check(d["tau_e_level"] == 2, f"loes: tau_e {tau} s should be Level 2, got {d['tau_e_level']}")

# --- the F-8 DFBW modes: a faster prefilter (ISAS 50/(s+50) vs 12/(s+12)) means less equivalent delay.
tau_e = {}
for mode in ["direct", "sas", "isas"]:
    d = run_json("identify", "loes", "--aircraft", f"f8-dfbw-landing:{mode}")
    if not d:
        continue
    tau_e[mode] = d["tau_e_s"]
    check(d["mismatch_exceeds_limit"] == (d["mismatch"] > d["mismatch_limit"]) and d["mismatch_limit"] == 10,
          f"f8 {mode}: flag {d['mismatch_exceeds_limit']} for mismatch {d['mismatch']}")
    # Actuator 1/12.5 s plus prefilter 1/12 or 1/50 s: the lags' sum bounds tau_e from above.
    lag_sum = 1 / 12.5 + (1 / 50 if mode == "isas" else 1 / 12)
    check(0.5 * lag_sum < d["tau_e_s"] < lag_sum, f"f8 {mode}: tau_e {d['tau_e_s']} vs lags {lag_sum}")
if len(tau_e) == 3:
    check(tau_e["isas"] < tau_e["sas"] - 0.03, f"f8: ISAS tau_e {tau_e['isas']} not below SAS {tau_e['sas']}")

# --- derivatives from a noise-free doublet flown on the catalogue UAV.
data = os.path.join(tmp, "doublet.csv")
run("identify", "fly", "--aircraft", "utility-uav", "--input", "doublet", "--pulse-width-s", "0.3",
    "--duration-s", "6", "--csv", data)
truth = {"CL_alpha": 0.088 / DEG, "CL_delta_e": 0.0031 / DEG, "Cm_alpha": 0.0005 / DEG, "Cm_q": -24.0,
         "Cm_delta_e": -0.018 / DEG}  # data/aircraft/utility-uav.toml
start_file = os.path.join(tmp, "start.toml")
with open(os.path.join(sys.argv[2], "aircraft", "utility-uav.toml")) as f:
    text = f.read()
# Start 30 % off the truth: a user's a-priori values.
text = text.replace("CL_alpha_per_deg = 0.088", "CL_alpha_per_deg = 0.11").replace(
    "Cm_q_per_rad = -24.0", "Cm_q_per_rad = -16.0").replace("Cm_delta_e_per_deg = -0.018", "Cm_delta_e_per_deg = -0.013")
with open(start_file, "w") as f:
    f.write(text)
out_toml = os.path.join(tmp, "identified.toml")
d = run_json("identify", "derivatives", "--data", data, "--model", start_file, "--write-aircraft", out_toml)
for key in ["parameters", "correlation", "residual_rms", "iterations", "converged"]:
    check(key in d, f"derivatives: lacks {key}")
if d:
    by = {p["name"]: p for p in d["parameters"]}
    for name, want in truth.items():
        p = by.get(name, {})
        check(set(p) >= {"name", "value", "cramer_rao_sd", "start"}, f"derivatives: {name} keys {sorted(p)}")
        check(abs(p.get("value", 1e9) - want) <= 1e-5 * max(1, abs(want)), f"derivatives: {name} {p.get('value')} vs {want}")
    check(abs(by["Cm_q"]["start"] + 16) < 1e-12, f"derivatives: Cm_q start {by['Cm_q']['start']}")
    n = len(d["correlation_order"])
    check(n == 8 and len(d["correlation"]) == n and all(len(r) == n for r in d["correlation"]),
          "derivatives: correlation not square over the estimated parameters")
    check(all(abs(d["correlation"][i][i] - 1) < 1e-9 for i in range(n)), "derivatives: correlation diagonal")
    check(d["converged"] is True and d["residual_rms"]["q_deg_s"] < 1e-6, f"derivatives: {d['residual_rms']}")
    with open(out_toml, "rb") as f:
        written = tomllib.load(f)
    check(abs(written["stability_derivatives"]["Cm_q_per_rad"] - by["Cm_q"]["value"]) < 1e-9,
          "write-aircraft: Cm_q differs from the report")
    # reckon reads it back: the LOES of the identified bare airframe has the catalogue's delay.
    l = run_json("identify", "loes", "--model", out_toml)
    check(abs(l.get("tau_e_s", 0) - 0.183) < 1e-6, f"identified aircraft: tau_e {l.get('tau_e_s')}")

# --estimate holds the others at their starts.
d = run_json("identify", "derivatives", "--data", data, "--aircraft", "utility-uav", "--estimate", "Cm_q,Cm_delta_e")
if d:
    check(d["correlation_order"] == ["Cm_q", "Cm_delta_e"], f"--estimate: order {d['correlation_order']}")
    held = [p for p in d["parameters"] if not p["estimated"]]
    check(all(p["value"] == p["start"] and p["cramer_rao_sd"] is None for p in held), "--estimate: held values moved")

# --- `reckon simulate --csv` writes alpha_deg and q_deg_s: a closed-loop tracking run (no
# turbulence, no noise) identifies the UAV exactly once the CSV's one-sample elevator timing
# (recorded at the stick sample before it acts) is estimated as an input delay.
exp = os.path.join(tmp, "tracking.toml")
with open(exp, "w") as f:
    f.write('name = "tracking"\naircraft = "utility-uav"\nseed = 1\nruns = 1\nduration_s = 20\n'
            '[pilot]\nmodel = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25\nneuromuscular_s = 0.1\n'
            '[task]\nname = "mil1797a-1a"\n')
sim_csv = os.path.join(tmp, "tracking.csv")
run("simulate", exp, "--csv", sim_csv)
if os.path.exists(sim_csv):
    with open(sim_csv) as f:
        header = [l for l in f if not l.startswith("#")][0].strip().split(",")
    check({"alpha_deg", "q_deg_s", "theta_deg", "elevator_deg"} <= set(header), f"simulate --csv header {header}")
    d = run_json("identify", "derivatives", "--data", sim_csv, "--model", start_file, "--estimate", "default,input_delay")
    if d:
        by = {p["name"]: p for p in d["parameters"]}
        for name, want in truth.items():
            check(abs(by[name]["value"] - want) <= 1e-5 * max(1, abs(want)), f"simulate csv: {name} {by[name]['value']} vs {want}")
        check(abs(by["input_delay"]["value"] + 1 / 120) < 1e-7, f"simulate csv: input_delay {by['input_delay']['value']}")
        # nz_g is in the CSV, so it is a measured output with its bias (the change from trim: 0).
        check("nz_g" in header and by.get("nz_bias", {}).get("estimated") is True,
              f"simulate csv: nz_g not used ({sorted(by)})")
        check(abs(by["nz_bias"]["value"]) < 1e-9 and d["residual_rms"].get("nz_g", 1) < 1e-7,
              f"simulate csv: nz_bias {by['nz_bias']['value']}, rms {d['residual_rms']}")
    # n_z = (u0/g)(q - alpha_dot) against the CSV's own alpha and q (central differences at 120 Hz)
    # where the elevator holds still: the plant's n_z is its airframe's, sign positive up.
    with open(sim_csv) as f:
        rows_sim = [r for r in csv.DictReader(l for l in f if not l.startswith("#"))]
    u0 = 0.0
    with open(os.path.join(sys.argv[2], "aircraft", "utility-uav.toml")) as f:
        for line in f:
            if line.strip().startswith("airspeed_ft_s"):
                u0 = float(line.split("=")[1].split("#")[0]) * 0.3048
    checked = 0
    for k in range(1, len(rows_sim) - 2):
        e = [float(rows_sim[j]["elevator_deg"]) for j in (k - 1, k, k + 1, k + 2)]
        if max(e) - min(e) > 1e-12:
            continue
        t = [float(rows_sim[j]["t_s"]) for j in (k - 1, k + 1)]
        adot = (float(rows_sim[k + 1]["alpha_deg"]) - float(rows_sim[k - 1]["alpha_deg"])) * DEG / (t[1] - t[0])
        want = u0 / 9.81456 * (float(rows_sim[k]["q_deg_s"]) * DEG - adot)
        got = float(rows_sim[k]["nz_g"])
        check(abs(got - want) < 2e-3 * max(0.05, abs(want)), f"simulate csv row {k}: nz_g {got} vs (u0/g)(q - alpha_dot) {want}")
        checked += 1
    check(checked > 100 and u0 > 0, f"simulate csv: only {checked} rows with a still elevator (u0 {u0})")
    # Without the nz_g column the fit is the one it was.
    stripped = os.path.join(tmp, "tracking-no-nz.csv")
    with open(stripped, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=[c for c in rows_sim[0] if c != "nz_g"], extrasaction="ignore")
        wr.writeheader()
        wr.writerows(rows_sim)
    d2 = run_json("identify", "derivatives", "--data", stripped, "--model", start_file, "--estimate", "default,input_delay")
    if d2:
        check("nz_g" not in d2["residual_rms"] and all(p["name"] != "nz_bias" for p in d2["parameters"]),
              "no nz_g column: nz still reported")

# --- --plot: Figure G.1's overlays (identification.svg/png) and the LOES Bode (loes.svg/png).
plot_dir = os.path.join(tmp, "plots")
d = run_json("identify", "derivatives", "--data", data, "--aircraft", "utility-uav", "--plot", plot_dir)
if d:
    check(sorted(os.path.basename(f) for f in d.get("plots", [])) == ["identification.png", "identification.svg"],
          f"derivatives --plot: {d.get('plots')}")
    with open(os.path.join(plot_dir, "identification.svg")) as f:
        svg = f.read()
    for needle in ["alpha (deg)", "q (deg/s)", "theta (deg)", "elevator (deg)", "identified model", "measured"]:
        check(needle in svg, f"identification.svg lacks {needle!r}")
    with open(os.path.join(plot_dir, "identification.png"), "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", "identification.png is not a PNG")
d = run_json("identify", "loes", "--aircraft", "utility-uav", "--plot", plot_dir)
if d:
    check(sorted(os.path.basename(f) for f in d.get("plots", [])) == ["loes.png", "loes.svg"], f"loes --plot: {d.get('plots')}")
    with open(os.path.join(plot_dir, "loes.svg")) as f:
        svg = f.read()
    check("gain (dB)" in svg and "phase (deg)" in svg and "LOES" in svg, "loes.svg lacks its panels")

# --- bad data: one line naming the column.
with open(data) as f:
    rows = list(csv.reader(f))


def write(name, rs):
    path = os.path.join(tmp, name)
    with open(path, "w", newline="") as f:
        csv.writer(f).writerows(rs)
    return path


missing = write("missing.csv", [[c if c != "q_deg_s" else "r" for c in rows[0]]] + rows[1:])
expect_input_error(["identify", "derivatives", "--data", missing, "--aircraft", "utility-uav"], "q_deg_s", "missing")
nan_rows = [r[:] for r in rows]
nan_rows[40][2] = "nan"
expect_input_error(["identify", "derivatives", "--data", write("nan.csv", nan_rows), "--aircraft", "utility-uav"],
                   "alpha_deg", "nan")
expect_input_error(["identify", "derivatives", "--data", write("short.csv", rows[:20]), "--aircraft", "utility-uav"],
                   "t_s", "too short")
flat = [rows[0]] + [[r[0], "0", *r[2:]] for r in rows[1:]]
expect_input_error(["identify", "derivatives", "--data", write("flat.csv", flat), "--aircraft", "utility-uav"],
                   "elevator_deg", "no excitation")
expect_input_error(["identify", "derivatives", "--data", data, "--aircraft", "utility-uav", "--estimate", "Cm_x"],
                   "--estimate", "Cm_x")
expect_input_error(["identify", "derivatives", "--data", data, "--model", mfile], "--model", "aircraft TOML")
expect_input_error(["identify", "loes", "--aircraft", "utility-uav", "--form", "alpha"], "--form", "alpha")
expect_input_error(["identify", "loes", "--aircraft", "utility-uav", "--w-min", "0"], "--w-min", "0")
expect_input_error(["identify", "derivatives", "--data", os.path.join(tmp, "none.csv"), "--aircraft", "utility-uav"],
                   "--data", "none.csv")
expect_input_error(["identify", "derivatives", "--data", data, "--aircraft", "utility-uav", "--estimate", "Cm_q,Cm_q"],
                   "--estimate", "Cm_q")
expect_input_error(["identify", "derivatives", "--aircraft", "utility-uav"], "data", "--db")
expect_input_error(["identify", "derivatives", "--data", data, "--db", data, "--pass", "1", "--aircraft", "utility-uav"],
                   "db", "not both")
expect_input_error(["identify", "derivatives", "--db", os.path.join(tmp, "none.db"), "--aircraft", "utility-uav"],
                   "db", "--pass")
expect_input_error(["identify", "derivatives", "--db", os.path.join(tmp, "none.db"), "--pass", "two",
                    "--aircraft", "utility-uav"], "pass", "two")
expect_input_error(["identify", "derivatives", "--db", os.path.join(tmp, "none.db"), "--pass", "1",
                    "--aircraft", "utility-uav"], "db", "none.db")
expect_input_error(["identify", "derivatives", "--data", data, "--aircraft", "utility-uav", "--estimate", "nz_bias"],
                   "nz_g", "absent")
expect_input_error(["identify", "fly", "--aircraft", "utility-uav", "--pulse-width-s", "-1", "--csv",
                    os.path.join(tmp, "x.csv")], "--pulse-width-s", "-1")
expect_input_error(["identify", "fly", "--aircraft", "utility-uav", "--input", "triplet", "--csv",
                    os.path.join(tmp, "x.csv")], "--input", "triplet")

contract.finish("identify_contracts")
