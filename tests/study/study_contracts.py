"""reckon study (issue 17 items 1, 2, 5, 8): a coarse-grid study of the
default aircraft writes report.html and study.json with every section; its
numbers equal the individual commands' on the same inputs (hq bandwidth,
hq neal-smith, hq ocm, sweep on the experiment files it wrote, design
sensitivity); each Level crossing lies between the grid points on either
side and `reckon hq` at the ends of its 1 ms bracket gives the two Levels;
the HTML parses with every image inline and nothing fetched; sharded runs
merge to the unsharded study; bad inputs are refused naming the field.

usage: study_contracts.py RECKON WORKDIR
"""
import html.parser
import json
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
import contract  # noqa: E402
from contract import fail, run, run_json, expect_error  # noqa: E402

contract.RECKON = sys.argv[1]
WORK = sys.argv[2]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)

GRID = "0:0.2:0.1"
RUNS = "3"
OUT = os.path.join(WORK, "coarse")
doc = run_json("study", "--delays", GRID, "--runs", RUNS, "--out", OUT, "--quiet")

# --- files and sections ---------------------------------------------------
for f in ["report.html", "study.json", "plots/bandwidth_chart.svg", "plots/bandwidth_chart.png", "plots/neal_smith_chart.svg",
          "plots/bode.svg", "plots/bode.png", "plots/nichols.svg", "plots/ratings_vs_delay.svg", "plots/rms_errors.svg",
          "plots/time_history_kalman.svg", "plots/time_history_kalman.png", "experiments/uncompensated.toml",
          "experiments/kalman.toml"]:
    p = os.path.join(OUT, f)
    if not os.path.isfile(p) or os.path.getsize(p) == 0:
        fail(f"study did not write {f}")
with open(os.path.join(OUT, "study.json")) as fh:
    on_disk = json.load(fh)
if on_disk != doc:
    fail("study.json differs from the document printed with --json")

for k in ["model", "model_delay_s", "category", "delays_s", "runs", "assumptions", "loops", "simulation", "robustness", "summary"]:
    if k not in doc:
        fail(f"study.json lacks {k}")
if doc.get("model") != "utility-uav":
    fail(f"default aircraft is {doc.get('model')!r}, not utility-uav")
if [l["label"] for l in doc["loops"]] != ["uncompensated", "leadlag", "predictor", "kalman"]:
    fail(f"default loops {[l['label'] for l in doc['loops']]}")
if abs(doc["delays_s"][-1] - 0.2) > 1e-12 or len(doc["delays_s"]) != 3:
    fail(f"grid {doc['delays_s']}")
if not doc["summary"] or "Neal-Smith" not in doc["summary"][0]:
    fail(f"summary {doc['summary']!r}")

# Default grid: the flight test's 0-200 ms in whole 30 Hz frames (checked on a
# state-space JSON model, which is quick: no simulation, no robustness).
ss = os.path.join(WORK, "sp.json")
with open(ss, "w") as fh:
    json.dump({"name": "short-period", "A": [[-1.2, 1.0, 0.0], [-6.0, -2.0, 0.0], [0.0, 1.0, 0.0]],
               "B": [[0.0], [8.0], [0.0]], "C": [[0.0, 0.0, 1.0]], "D": [[0.0]], "input": "stick", "output": "theta",
               "sign": "pilot", "delay_s": 0.1}, fh)
ssdoc = run_json("study", "--model", ss, "--compensators", "leadlag", "--out", os.path.join(WORK, "ss"), "--quiet")
if ssdoc:
    want = [k / 30 for k in range(7)]
    if len(ssdoc["delays_s"]) != 7 or max(abs(a - b) for a, b in zip(ssdoc["delays_s"], want)) > 1e-12:
        fail(f"default delays {ssdoc['delays_s']} are not the flight test's 0-200 ms in frames")
    if "skipped" not in ssdoc["simulation"] or "skipped" not in ssdoc["robustness"]:
        fail("a state-space model without an aircraft was simulated")
    if not os.path.isfile(os.path.join(WORK, "ss", "report.html")):
        fail("no report for the state-space model")

# --- numbers equal the individual commands' ---------------------------------
def strip(p, drop=("level",)):
    return {k: v for k, v in p.items() if k not in drop}

for loop in doc["loops"]:
    comp = ["--compensator", loop["spec"]] if loop["spec"] else []
    bw = run_json("hq", "bandwidth", "--aircraft", "utility-uav", "--category", "A", "--delays", GRID, *comp)
    ns = run_json("hq", "neal-smith", "--aircraft", "utility-uav", "--category", "A", "--delays", GRID, *comp)
    oc = run_json("hq", "ocm", "--aircraft", "utility-uav", "--delays", GRID, *comp)
    if bw.get("points") != loop["bandwidth"]:
        fail(f"{loop['label']}: study's Bandwidth points differ from hq bandwidth's")
    if ns.get("points") != loop["neal_smith"]:
        fail(f"{loop['label']}: study's Neal-Smith points differ from hq neal-smith's")
    if [strip(p) for p in oc.get("points", [])] != [strip(p) for p in loop["ocm"]]:
        fail(f"{loop['label']}: study's OCM points differ from hq ocm's")
    if bw.get("compensator") != loop["compensator"]:
        fail(f"{loop['label']}: compensator {loop['compensator']!r} vs hq's {bw.get('compensator')!r}")
    for p in loop["ocm"]:
        h = p["hqr"]
        if p["level"] != (1 if h <= 3.5 else 2 if h <= 6.5 else 3):
            fail(f"{loop['label']}: OCM Level {p['level']} for HQR {h}")
    sw = run_json("sweep", os.path.join(OUT, loop["monte_carlo"]["experiment_file"]), "--delays", GRID, "--runs", RUNS)
    mine = loop["monte_carlo"]["points"]
    if len(sw.get("points", [])) != len(mine):
        fail(f"{loop['label']}: sweep gave {len(sw.get('points', []))} points, the study {len(mine)}")
    for a, b in zip(sw.get("points", []), mine):
        for k in ["rmste_deg", "rmsde_deg", "pct_desired", "pct_adequate", "pio_runs", "total_delay_s", "index",
                  "additional_delay_s"]:
            if a.get(k) != b.get(k):
                fail(f"{loop['label']} @ {b['additional_delay_ms']} ms: {k} study {b.get(k)} vs sweep {a.get(k)}")
    for b in mine:
        if not (b["rmste_deg"]["ci90"] > 0 and b["rmste_deg"]["n"] == int(RUNS)):
            fail(f"{loop['label']}: RMSTE confidence interval {b['rmste_deg']}")

sens = run_json("design", "sensitivity", "--aircraft", "utility-uav", "--category", "A", "--delay", "0.2")
if sens != doc["robustness"]:
    fail("the study's robustness section differs from design sensitivity --delay 0.2")
if doc["robustness"].get("fractions") != {"literal": 0.5, "derivative": 0.2, "delay": 0.33}:
    fail(f"robustness fractions {doc['robustness'].get('fractions')}")

# --- Level crossings --------------------------------------------------------
def level_of(criterion, spec, delay):
    comp = ["--compensator", spec] if spec else []
    d = "%.9f" % delay
    if criterion == "bandwidth":
        p = run_json("hq", "bandwidth", "--aircraft", "utility-uav", "--delay", d, *comp)["points"][0]
        return p["level"] if p["level"] is not None else p["level_at_zero_tau_p"]
    if criterion == "neal_smith":
        return run_json("hq", "neal-smith", "--aircraft", "utility-uav", "--delay", d, *comp)["points"][0]["level"]
    h = run_json("hq", "ocm", "--aircraft", "utility-uav", "--delay", d, *comp)["points"][0]["hqr"]
    return 1 if h <= 3.5 else 2 if h <= 6.5 else 3

grid = doc["delays_s"]
found = 0
for loop in doc["loops"]:
    levels = {"bandwidth": [p["level"] if p["level"] is not None else p["level_at_zero_tau_p"] for p in loop["bandwidth"]],
              "neal_smith": [p["level"] for p in loop["neal_smith"]], "ocm": [p["level"] for p in loop["ocm"]]}
    for c in loop["crossings"]:
        lv, L = levels[c["criterion"]], c["level"]
        tag = f"{loop['label']} {c['criterion']} -> Level {L}"
        if c["status"] == "found":
            found += 1
            lo, hi = c["grid_s"]
            i = grid.index(hi)
            if grid[i - 1] != lo:
                fail(f"{tag}: grid bracket {lo}, {hi} not adjacent grid points")
            if not (lv[i - 1] < L <= lv[i]):
                fail(f"{tag}: grid Levels {lv[i-1]} -> {lv[i]} do not bracket Level {L}")
            if not (lo < c["delay_s"] < hi):
                fail(f"{tag}: crossing {c['delay_s']} outside its grid points {lo}, {hi}")
            b0, b1 = c["bracket_s"]
            if not (lo <= b0 <= c["delay_s"] <= b1 <= hi and b1 - b0 <= 1e-3):
                fail(f"{tag}: bracket {b0}, {b1} wider than 1 ms or not around {c['delay_s']}")
            if not (level_of(c["criterion"], loop["spec"], b0) < L <= level_of(c["criterion"], loop["spec"], b1)):
                fail(f"{tag}: hq at {b0} and {b1} s does not change Level there")
        elif c["status"] == "at_zero":
            if not lv[0] >= L:
                fail(f"{tag}: at_zero but Level {lv[0]} at 0")
        elif c["status"] == "beyond_grid":
            if max(lv) >= L:
                fail(f"{tag}: beyond_grid but Level {max(lv)} on the grid")
        elif c["status"] == "undefined":
            # The criterion has no solution at the upper grid point; every point before it is better than L.
            i = grid.index(c["grid_s"][1])
            if lv[i] is not None or any(v is None or v >= L for v in lv[:i]):
                fail(f"{tag}: undefined at {c['grid_s'][1]} s but Levels {lv}")
        else:
            fail(f"{tag}: status {c['status']}")
if found < 3:
    fail(f"only {found} crossings found between grid points on the coarse grid")

# --- HTML: parses, every image inline, nothing fetched ------------------------
VOID = {"meta", "br", "hr", "img", "input", "link", "wbr", "col", "area", "base", "source", "track", "embed", "param"}


class Checker(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.errors, self.svgs, self.ids, self.text = [], [], 0, [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "svg":
            self.svgs += 1
        if tag in ("img", "script", "iframe", "link", "object", "embed"):
            self.errors.append(f"<{tag}> in the report (only inline SVG is allowed)")
        for k, v in attrs:
            if k in ("src", "href", "xlink:href") and v and not v.startswith("#"):
                self.errors.append(f"<{tag} {k}={v!r}> refers outside the page")
        if "id" in a:
            self.ids.append(a["id"])
        if tag not in VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID:
            self.stack.pop()

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes {self.stack[-1] if self.stack else 'nothing'}")
        else:
            self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


with open(os.path.join(OUT, "report.html"), encoding="utf-8") as fh:
    page = fh.read()
ch = Checker()
ch.feed(page)
ch.close()
for e in ch.errors[:5]:
    fail(f"report.html: {e}")
if ch.stack:
    fail(f"report.html: unclosed {ch.stack}")
n_fig = page.count("<figure>")
if ch.svgs != n_fig or n_fig < 9:
    fail(f"report.html: {ch.svgs} inline SVGs for {n_fig} figures (want every figure inline, >= 9)")
if len(ch.ids) != len(set(ch.ids)):
    fail("report.html: repeated element ids")
for sec in ["summary", "loops", "crossings", "bandwidth", "neal-smith", "ocm", "frequency", "simulation", "robustness", "reproduce"]:
    if f'id="{sec}"' not in page:
        fail(f"report.html lacks the section {sec}")
text = " ".join(ch.text)
for line in doc["summary"]:
    if line not in text:
        fail(f"report.html does not show the summary line {line!r}")
# Numbers shown are the JSON's: every crossing found appears in ms with one decimal.
for loop in doc["loops"]:
    for c in loop["crossings"]:
        if c["status"] == "found" and ("%.1f ms" % c["delay_ms"]) not in text:
            fail(f"report.html does not show the crossing {c['delay_ms']} ms")
    for p in loop["monte_carlo"]["points"]:
        if ("%.4f" % p["rmste_deg"]["mean"]) not in text:
            fail(f"report.html does not show RMSTE {p['rmste_deg']['mean']}")
if "runs per point (fewer than the thesis" not in text:
    fail("report.html does not say the runs were fewer than 20")

# --- shards merge to the whole study ------------------------------------------
shards = []
for i in range(2):
    d = os.path.join(WORK, f"shard{i}")
    s = run_json("study", "--delays", GRID, "--runs", RUNS, "--out", d, "--quiet", "--shard", f"{i}/2",
                 "--compensators", "leadlag")
    shards.append(os.path.join(d, "study.json"))
    if s and s.get("complete") is not False:
        fail("a shard says it is complete")
whole = run_json("study", "--delays", GRID, "--runs", RUNS, "--out", os.path.join(WORK, "whole"), "--quiet",
                 "--compensators", "leadlag")
merged = run_json("study", "merge", *shards, "--out", os.path.join(WORK, "merged"))
if merged:
    if not merged.get("complete"):
        fail(f"merged study incomplete: {merged.get('missing_points')}")
    for lw, lm in zip(whole.get("loops", []), merged.get("loops", [])):
        if lw["monte_carlo"]["points"] != lm["monte_carlo"]["points"]:
            fail(f"{lw['label']}: merged shards' Monte Carlo points differ from the unsharded study's")
    if merged.get("summary") != whole.get("summary"):
        fail("merged summary differs from the unsharded study's")
    if not os.path.isfile(os.path.join(WORK, "merged", "report.html")):
        fail("study merge wrote no report")
expect_error(["study", "merge", shards[0], shards[0], "--out", os.path.join(WORK, "m2")], "appears in two shards")

# --- text output: the report's path and the summary lines ----------------------
p = run("study", "--delays", GRID, "--runs", "2", "--out", os.path.join(WORK, "text"), "--compensators", "leadlag")
if "report: " + os.path.join(WORK, "text", "report.html") not in p.stdout or "- Neal-Smith" not in p.stdout:
    fail(f"text output lacks the report path or summary: {p.stdout[:300]!r}")
if p.stderr.strip():
    fail(f"progress bar written to a stderr that is not a terminal: {p.stderr[:200]!r}")

# --- bad inputs ------------------------------------------------------------------
bad = os.path.join(WORK, "bad")
expect_error(["study", "--delays", "0.2:0:0.1", "--out", bad], "--delays", "0.2:0:0.1")
expect_error(["study", "--delays", "-0.1:0.1:0.1", "--out", bad], "--delays", "-0.1")
expect_error(["study", "--runs", "0", "--out", bad], "--runs", "0")
expect_error(["study", "--compensators", "smith", "--out", bad], "--compensators", "smith")
expect_error(["study", "--compensators", "kalman,kalman", "--out", bad], "--compensators", "kalman")
expect_error(["study", "--compensators", "leadlag:wc=-1", "--out", bad], "compensator.wc", "-1")
expect_error(["study", "--category", "D", "--out", bad], "--category", "D")
expect_error(["study", "--shard", "2/2", "--out", bad], "--shard", "2/2")
expect_error(["study", "--aircraft", "no-such-plane", "--out", bad], "no-such-plane")
expect_error(["study", "--model", os.path.join(WORK, "missing.toml"), "--out", bad], "missing.toml")
expect_error(["study", "merge", os.path.join(WORK, "sp.json"), "--out", bad], "sp.json")

contract.finish("study_contracts")
