#!/usr/bin/env python3
"""Contract tests of `reckon stats ...` and `reckon reproduce stats`: exactly one
JSON document on stdout, published values reproduced, errors as one line on
stderr naming field and value, and no NaN printed as a number.
Usage: cli_stats_test.py RECKON THESIS_DATA_DIR"""
import json, math, os, subprocess, sys, tempfile

reckon, data = sys.argv[1], sys.argv[2]
failures = []


def run(*args, ok=True):
    p = subprocess.run([reckon, *args], capture_output=True, text=True)
    if ok and p.returncode != 0:
        failures.append(f"{args}: exit {p.returncode}: {p.stderr.strip()}")
    return p


def doc(*args):
    p = run(*args)
    try:
        return json.loads(p.stdout, parse_constant=lambda c: failures.append(f"{args}: {c} in JSON"))
    except json.JSONDecodeError as e:
        failures.append(f"{args}: stdout is not one JSON document: {e}")
        return {}


def check(cond, what):
    if not cond:
        failures.append(what)


# describe: every row of Table F.5 (baseline CHR) to its printed digits.
d = doc("stats", "describe", "--data", f"{data}/f3_baseline_processed.csv", "--value", "chr",
        "--by", "tau_d_ms", "--groups", "rp", "--json")
published = {}
with open(f"{data}/descriptive_F5_baseline_chr.csv") as f:
    header = f.readline().strip().split(",")
    for line in f:
        row = dict(zip(header, line.strip().split(",")))
        published[(row["group"], float(row["tau_ms"]))] = row
check(len(d.get("rows", [])) == len(published) == 18, "describe F.5: 18 rows")
for r in d.get("rows", []):
    p = published[(r["group"], r["key"]["tau_d_ms"])]
    for k in ["n", "mean", "min", "max", "std", "lower_ci", "upper_ci"]:
        decimals = len(p[k].split(".")[1]) if "." in p[k] else 0
        check(abs(r[k] - float(p[k])) <= 0.5 * 10 ** -decimals + 1e-12, f"F.5 {r['group']} {r['key']} {k}: {r[k]} vs {p[k]}")

# describe: Table F.8 from Table 5.1/F.7, with the thesis's rule for the X
# entries (after PIOR 5 they count as 5; sessions not flown are left out).
d = doc("stats", "describe", "--data", f"{data}/t5_1_f7_simulator_pior.csv", "--value", "pior", "--by",
        "session,tau_d_ms", "--exclude", "status=session_not_flown", "--fill", "5", "--json")
with open(f"{data}/descriptive_F8_simulator_pior.csv") as f:
    header = f.readline().strip().split(",")
    f8 = {(r["group"], float(r["tau_ms"])): r for r in (dict(zip(header, l.strip().split(","))) for l in f)}
check(len(d.get("rows", [])) == len(f8) == 18, "describe F.8: 18 rows")
for r in d.get("rows", []):
    p = f8[(f"Session {r['key']['session']}", r["key"]["tau_d_ms"])]
    for k in ["n", "mean", "min", "max", "std", "lower_ci", "upper_ci"]:
        decimals = len(p[k].split(".")[1]) if "." in p[k] else 0
        check(abs(r[k] - float(p[k])) <= 0.5 * 10 ** -decimals + 1e-12, f"F.8 {r['key']} {k}: {r[k]} vs {p[k]}")

# describe: N = 1 gives nulls and a reason, not NaN.
with tempfile.TemporaryDirectory() as tmp:
    one = os.path.join(tmp, "one.csv")
    with open(one, "w") as f:
        f.write("rp,tau_d_ms,chr\n1,33,5\n2,33,6\n3,67,4\n")
    d = doc("stats", "describe", "--data", one, "--value", "chr", "--by", "tau_d_ms", "--json")
    single = [r for r in d.get("rows", []) if r["key"]["tau_d_ms"] == 67][0]
    check(single["n"] == 1 and single["std"] is None and single["lower_ci"] is None and "undefined" in single,
          f"N = 1 row: {single}")
    bad = os.path.join(tmp, "bad.csv")
    with open(bad, "w") as f:
        f.write("rp,chr\n1,5\n2,five\n")
    p = run("stats", "describe", "--data", bad, "--value", "chr", "--json", ok=False)
    check(p.returncode != 0 and p.stdout == "" and len(p.stderr.strip().splitlines()) == 1 and "'five'" in p.stderr
          and "chr" in p.stderr, f"non-numeric cell: rc {p.returncode} stderr {p.stderr!r}")
    p = run("stats", "describe", "--data", bad, "--value", "pior", "--json", ok=False)
    check(p.returncode != 0 and "'pior'" in p.stderr and len(p.stderr.strip().splitlines()) == 1,
          f"missing column: {p.stderr!r}")

# ttest: Pilot vs FTE tau_d,max (Table F.1): not different at 90 %.
d = doc("stats", "ttest", "--data", f"{data}/f1_max_additional_delay.csv", "--value", "tau_d_max_ms",
        "--compare", "rp", "--json")
r = d.get("rows", [{}])[0]
check(abs(r.get("t", 0) + 0.6381531231) < 1e-8 and r.get("significant") is False, f"ttest F.1: {r}")
# ttest with zero variance in both groups (baseline CHR at 33 ms): t null, significant.
d = doc("stats", "ttest", "--data", f"{data}/f3_baseline_processed.csv", "--value", "chr", "--compare", "rp",
        "--by", "tau_d_ms", "--json")
r33 = [r for r in d.get("rows", []) if r["key"]["tau_d_ms"] == 33][0]
check(r33["t"] is None and r33["significant"] is True and "note" in r33, f"ttest CHR 33 ms: {r33}")

# chi2: baseline vs predictor CHR differ overall (thesis F.3.2).
d = doc("stats", "chi2", "--data", f"{data}/f3_baseline_processed.csv", "--data2", f"{data}/f9_f10_predictor.csv",
        "--value", "chr", "--by", "tau_d_ms", "--json")
check(d.get("levels") == 6 and d.get("significant") is True, f"chi2 CHR baseline vs predictor: {d.get('statistic')}")

# rsm: F.9 from Table F.15.
d = doc("stats", "rsm", "--data", f"{data}/f15_delay_uncertainty.csv", "--response", "rmste_deg", "--factors",
        "group:Pilot/FTE,task:1A/2A/2B,tau_d_comp_ms", "--interactions",
        "group*task,group*tau_d_comp_ms,task*tau_d_comp_ms,group*task*tau_d_comp_ms", "--json")
best = {t["term"]: t["coefficient"] for t in d.get("best", {}).get("terms", [])}
check(set(best) == {"intercept", "group", "task"} and abs(best["intercept"] - 2.3596) < 5e-5
      and abs(best["group"] - 0.2468) < 5e-5 and abs(best["task"] + 0.3704) < 5e-5, f"rsm F.9: {best}")

# reproduce stats: 1365 values, 12 not reproducible, none unexplained.
d = doc("reproduce", "stats", "--data-dir", data, "--json")
s = d.get("summary", {})
check(s.get("descriptive_values") == 1365 and s.get("not_reproducible") == 12, f"reproduce summary: {s}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("cli stats: all checks passed")
