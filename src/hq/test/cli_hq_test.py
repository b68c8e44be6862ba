"""Contract tests of `reckon hq ...` and `reckon reproduce hq`: the JSON keys
issue 3 names, nulls with reasons (never NaN), and one-line errors naming the
field and value. Usage: python3 cli_hq_test.py /path/to/reckon"""
import json
import math
import subprocess
import sys

RECKON = sys.argv[1]
failures = []


def run(*args):
    p = subprocess.run([RECKON, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)


def no_nan(doc):
    if isinstance(doc, float):
        return math.isfinite(doc)
    if isinstance(doc, dict):
        return all(no_nan(v) for v in doc.values())
    if isinstance(doc, list):
        return all(no_nan(v) for v in doc)
    return True


# Bandwidth keys and the delay bookkeeping.
rc, out, err = run("hq", "bandwidth", "--aircraft", "utility-uav", "--delays", "0:0.2:0.1", "--json")
check(rc == 0, "bandwidth exit 0: " + err)
doc = json.loads(out)
keys = {"delay_s", "omega_180_rad_s", "omega_bw_phase_rad_s", "omega_bw_gain_rad_s", "omega_bw_rad_s",
        "limited_by", "tau_p_s", "level", "chr_fixed_base", "chr_inflight", "total_delay_s"}
check(len(doc["points"]) == 3, "three delays")
for p in doc["points"]:
    check(keys <= set(p), "bandwidth keys: missing %s" % (keys - set(p)))
    check(abs(p["total_delay_s"] - p["delay_s"] - 0.183) < 1e-12, "total delay = baseline 0.183 + delay")
# omega_BW falls and tau_p grows with delay.
bw = [p["omega_bw_rad_s"] for p in doc["points"]]
tp = [p["tau_p_s"] for p in doc["points"]]
check(bw[0] > bw[1] > bw[2] and tp[0] < tp[1] < tp[2], "bandwidth trend with delay")

# A plant that never reaches -180 deg: nulls with reasons.
with open("hq_cli_never180.json", "w") as f:
    json.dump({"name": "lag", "A": [[0, 1], [0, -1]], "B": [[0], [1]], "C": [[1, 0]], "D": [[0]], "delay_s": 0.0}, f)
rc, out, err = run("hq", "bandwidth", "--model", "hq_cli_never180.json", "--delay", "0", "--json")
p = json.loads(out)["points"][0]
check(p["tau_p_s"] is None and p["level"] is None and "tau_p_s" in p["reasons"], "undefined tau_p is null with a reason")
check(abs(p["omega_bw_phase_rad_s"] - 1.0) < 1e-9, "1/(s(s+1)) phase bandwidth 1 rad/s")

# Neal-Smith and OCM keys.
rc, out, err = run("hq", "neal-smith", "--aircraft", "f8-dfbw-landing", "--category", "C", "--delay", "0.06", "--json")
check(rc == 0, "neal-smith exit 0: " + err)
p = json.loads(out)["points"][0]
for k in ["delay_s", "pilot_gain", "lead_s", "lag_s", "compensation_deg", "resonance_db", "droop_db",
          "phase_margin_deg", "level"]:
    check(k in p, "neal-smith key " + k)
check(abs(p["droop_db"] + 3) < 1e-6, "droop -3 dB")
rc, out, err = run("hq", "ocm", "--aircraft", "vra-105", "--delays", "0:0.4:0.2", "--json")
check(rc == 0, "ocm exit 0: " + err)
pts = json.loads(out)["points"]
for p in pts:
    for k in ["delay_s", "cost_J", "rms_error", "crossover_rad_s", "hqr"]:
        check(k in p, "ocm key " + k)
check(pts[0]["crossover_rad_s"] > pts[1]["crossover_rad_s"] > pts[2]["crossover_rad_s"], "OCM crossover regression")

# The OCM on the Section 5.5 Kalman predictor views (failed with an
# indefinite covariance / no stabilising Riccati solution before the OCM took
# a minimal realisation of the controlled element): finite outputs, and the
# same pilot as the state predictor, whose linear view is the same transfer
# function, and better than the uncompensated delayed UAV.
def ocm_point(*extra):
    rc, out, err = run("hq", "ocm", "--aircraft", "utility-uav", "--delay", "0.1", "--json", *extra)
    check(rc == 0, "ocm %s exit 0: %s" % (extra, err))
    return json.loads(out)["points"][0] if rc == 0 else None
kal = ocm_point("--compensator", "kalman:measure=alpha-q-theta-kalman,delay=0.1")
aq = ocm_point("--compensator", "kalman:measure=alpha-q,delay=0.1")
pred = ocm_point("--compensator", "predictor:delay=0.1")
unc = ocm_point()
if kal and aq and pred and unc:
    check(no_nan(kal) and no_nan(aq), "kalman OCM outputs finite")
    for k in ["cost_J", "rms_error", "crossover_rad_s", "phase_margin_deg", "hqr"]:
        check(isinstance(kal[k], float) and math.isfinite(kal[k]), "kalman OCM %s finite: %s" % (k, kal[k]))
    check(abs(kal["cost_J"] / pred["cost_J"] - 1) < 1e-5, "alpha-q-theta-kalman OCM J %s = predictor's %s" % (kal["cost_J"], pred["cost_J"]))
    check(abs(kal["neuromuscular_lag_s"] - 0.1) < 1e-6, "kalman OCM tau_N 0.1 s")
    check(0.05 < aq["cost_J"] < kal["cost_J"] < unc["cost_J"], "OCM J: alpha-q %s < alpha-q-theta-kalman %s < uncompensated %s" % (aq["cost_J"], kal["cost_J"], unc["cost_J"]))

# Issue 4's check through the command line: the predictor-compensated VRA 105
# (Category C, +0.1 s) grades as the delay-free loop (resonance within 0.3 dB,
# compensation within 1 deg, same Level), the uncompensated one does not; with
# the pure pilot in the stability check (--stability-pole 0) there is no
# stable pilot, the feedthrough reason (docs/compensate.md).
def ns_point(*extra):
    rc, out, err = run("hq", "neal-smith", "--aircraft", "vra-105", "--category", "C", "--json", *extra)
    check(rc == 0, "neal-smith %s exit 0: %s" % (extra, err))
    return json.loads(out)["points"][0]
free = ns_point("--delay", "0")
unc = ns_point("--delay", "0.1")
comp = ns_point("--delay", "0.1", "--compensator", "predictor:delay=0.1")
strict = ns_point("--delay", "0.1", "--compensator", "predictor:delay=0.1", "--stability-pole", "0")
check(comp["stability_pole_rad_s"] == 20.0, "default pilot roll-off 20 rad/s")
check(abs(comp["resonance_db"] - free["resonance_db"]) < 0.3, "compensated resonance as delay-free: %r" % comp)
check(abs(comp["compensation_deg"] - free["compensation_deg"]) < 1.0, "compensated compensation as delay-free")
check(comp["level"] == free["level"], "compensated Level as delay-free")
check(abs(unc["compensation_deg"] - free["compensation_deg"]) > 5.0, "uncompensated compensation differs")
check(strict["resonance_db"] is None and "destabilises" in strict["reasons"]["resonance_db"], "strict check: no stable pilot")

# Bad input: non-zero exit, one line naming field and value.
for args, field in [(["hq", "bandwidth", "--aircraft", "utility-uav", "--delays", "0.3:0.1:0.1"], "--delays"),
                    (["hq", "bandwidth", "--aircraft", "utility-uav", "--category", "D"], "--category"),
                    (["hq", "neal-smith", "--aircraft", "utility-uav", "--variant", "new"], "--variant"),
                    (["hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "-0.1"], "--delay"),
                    (["hq", "neal-smith", "--aircraft", "utility-uav", "--stability-pole", "-1"], "--stability-pole"),
                    (["hq", "neal-smith", "--aircraft", "utility-uav", "--stability-pole", "nan"], "--stability-pole"),
                    (["hq", "bandwidth", "--aircraft", "utility-uav", "--compensator", "bogus"], "compensator")]:
    rc, out, err = run(*args)
    check(rc != 0 and out == "" and field in err and len(err.strip().splitlines()) == 1,
          "bad input %s -> %r" % (args, err))
with open("hq_cli_unstable.json", "w") as f:
    json.dump({"name": "unstable", "A": [[1.0]], "B": [[1]], "C": [[1]], "D": [[0]], "delay_s": 0.1}, f)
rc, out, err = run("hq", "bandwidth", "--model", "hq_cli_unstable.json", "--json")
check(rc != 0 and "unstable" in err, "unstable plant is an error: " + err)

# Issue 15: a model in body axes gives the pilot-sign results and says so.
rc, out, err = run("model", "show", "--aircraft", "utility-uav", "--json")
show = json.loads(out)
for sign, name in [(1, "hq_cli_pilot.json"), (-1, "hq_cli_body.json")]:
    with open(name, "w") as f:
        json.dump({"name": "uav", "A": show["A"], "B": [[sign * x for x in r] for r in show["B"]], "C": show["C"],
                   "D": [[sign * x for x in r] for r in show["D"]], "delay_s": show["delay_s"]}, f)
for crit in [["bandwidth"], ["neal-smith"], ["ocm"]]:
    docs = []
    for name in ["hq_cli_pilot.json", "hq_cli_body.json"]:
        rc, out, err = run("hq", *crit, "--model", name, "--delays", "0:0.2:0.1", "--json")
        check(rc == 0, "%s %s exit 0: %s" % (crit, name, err))
        docs.append(json.loads(out))
    check(docs[0]["input_sign"] == 1 and docs[1]["input_sign"] == -1, "input_sign %s" % crit)
    check(docs[1]["sign_convention"] == "body" and docs[1]["sign_from"] == "detected", "body detected %s" % crit)
    check(docs[0]["points"] == docs[1]["points"], "body-axis points equal the pilot-sign ones: %s" % crit)
# Several models in one process: one document per model, as each alone.
rc, out, err = run("hq", "bandwidth", "--model", "hq_cli_pilot.json", "--model", "hq_cli_body.json", "--delays",
                   "0:0.2:0.1", "--json")
check(rc == 0, "two --model exit 0: " + err)
many = json.loads(out)["models"] if rc == 0 else []
rc, out, err = run("hq", "bandwidth", "--model", "hq_cli_body.json", "--delays", "0:0.2:0.1", "--json")
check(len(many) == 2 and many[1] == json.loads(out) and many[0]["points"] == many[1]["points"],
      "--model repeated gives each model's own document")
# The same two models from a list file (--models): the same documents.
with open("hq_cli_models.txt", "w") as f:
    f.write("# two models\nhq_cli_pilot.json\n\n  hq_cli_body.json  \n")
rc, out, err = run("hq", "bandwidth", "--models", "hq_cli_models.txt", "--delays", "0:0.2:0.1", "--json")
check(rc == 0 and json.loads(out)["models"] == many, "--models LIST equals --model repeated: " + err)
with open("hq_cli_empty.txt", "w") as f:
    f.write("# nothing\n")
rc, out, err = run("hq", "bandwidth", "--models", "hq_cli_empty.txt")
check(rc == 2 and "--models" in err, "an empty --models list is refused naming the flag: " + err)
# Degenerate models and huge delays (issue 16 class 2): a one-line error in
# bounded time, exit 2 for the model, 3 for what did not converge.
with open("hq_cli_zero_gain.json", "w") as f:
    json.dump({"name": "zero", "sign": "pilot", "A": [[-1, 0], [0, -2]], "B": [[1], [1]], "C": [[0, 0]], "D": [[0]]}, f)
with open("hq_cli_all_zero.json", "w") as f:
    json.dump({"name": "allzero", "sign": "pilot", "A": [[0, 0], [0, 0]], "B": [[0], [0]], "C": [[0, 0]], "D": [[0]]}, f)
for crit in ["bandwidth", "neal-smith", "ocm"]:
    for name in ["hq_cli_zero_gain.json", "hq_cli_all_zero.json"]:
        rc, out, err = run("hq", crit, "--model", name)
        check(rc == 2 and "zero gain" in err and err.count("\n") == 1, "%s of %s refused: %d %s" % (crit, name, rc, err))
for args in [["ocm", "--aircraft", "vra-105", "--delay", "1e6"], ["neal-smith", "--aircraft", "vra-105", "--delay", "1e6"],
             ["bandwidth", "--aircraft", "vra-105", "--delay", "1e6", "--json"],
             ["bandwidth", "--aircraft", "utility-uav", "--compensator", "predictor:washout=1e-300"]]:
    p = subprocess.run([RECKON, "hq", *args], capture_output=True, text=True, timeout=10)
    # Since issue 16 these delays and this washout are outside the documented
    # ranges (common/limits.h) and are refused at entry (exit 2); what is
    # checked is that they end at once with one line, never a hang.
    check(p.returncode in (0, 2, 3) and (p.returncode == 0 or p.stderr.count("\n") == 1),
          "hq %s ends with a result or one error: %d %s" % (" ".join(args), p.returncode, p.stderr))
    if args[0] == "bandwidth" and p.returncode == 0 and "--json" in args:
        pt = json.loads(p.stdout)["points"][0]
        check(pt["omega_180_rad_s"] is None and pt["level"] is None, "1e6 s of delay: no omega_180 " + p.stdout[:200])
rc, out, err = run("hq", "bandwidth", "--model", "hq_cli_body.json")
check(rc == 0 and "input_sign -1" in out and "5.4776" in out, "text note and omega_180 5.48: " + out)
# Undecidable: a non-minimum-phase zero at 0.5 rad/s, (0.5 - s)/(s (s + 2)).
with open("hq_cli_nmp.json", "w") as f:
    json.dump({"name": "nmp", "A": [[0, 1], [0, -2]], "B": [[0], [1]], "C": [[0.5, -1]], "D": [[0]]}, f)
rc, out, err = run("hq", "bandwidth", "--model", "hq_cli_nmp.json")
check(rc != 0 and err.startswith("reckon: sign") or "sign =" in err, "undecidable sign names the field: " + err)
# The simulation flies the same aircraft from a TOML in the pilot's sign.
import os
src = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "data", "aircraft",
                        "utility-uav.toml")).read()
src = src.replace("CL_delta_e_per_deg = 0.0031", "CL_delta_e_per_deg = -0.0031").replace(
    "Cm_delta_e_per_deg = -0.018", "Cm_delta_e_per_deg = 0.018")
open("hq_cli_uav_pilot.toml", "w").write(src)
sims = []
for ac in ['aircraft = "utility-uav"', 'aircraft_file = "hq_cli_uav_pilot.toml"']:
    with open("hq_cli_exp.toml", "w") as f:
        f.write('name = "sign"\n%s\nseed = 3\nruns = 2\n[delays]\nadditional_ms = 100\n'
                '[pilot]\nmodel = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25\nneuromuscular_s = 0.1\n'
                '[task]\nname = "mil1797a-1a"\n' % ac)
    rc, out, err = run("simulate", "hq_cli_exp.toml", "--json")
    check(rc == 0, "simulate exit 0: " + err)
    sims.append(json.loads(out) if rc == 0 else {})
strip = lambda d: {k: v for k, v in d.items() if k not in ("aircraft", "experiment", "file", "input_sign", "sign_convention")}
check(sims[0].get("input_sign") == 1 and sims[1].get("input_sign") == -1, "simulate says which sign it used")
check("rmste_deg" in sims[0] and sims[0]["rmste_deg"] and strip(sims[0]) == strip(sims[1]),
      "simulation (RMS errors, overshoot, PIO counts) of the pilot-sign TOML equals the catalogue aircraft's")

# Reproduction summary.
rc, out, err = run("reproduce", "hq", "--json")
check(rc == 0, "reproduce hq exit 0: " + err)
doc = json.loads(out)
for m in ["bandwidth", "neal_smith", "ocm"]:
    check({"mae_chr", "level_agreement"} <= set(doc["summary"][m]), "summary keys " + m)
check(len(doc["points"]) > 40, "reproduction points")
check(no_nan(doc), "no NaN in reproduce hq")

print("cli_hq: %d failures" % len(failures))
sys.exit(1 if failures else 0)
