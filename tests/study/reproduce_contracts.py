"""`reckon reproduce all` (issue 17 item 4): DIR/report.html and
DIR/reproduce.json are written; the HTML parses, every figure is inline SVG
and nothing points off the page; the documents embedded for hq, sim and
stats equal what `reproduce hq|sim|stats --json` print (1e-12 relative), and
every row's numbers are the ones its JSON pointers name; each verdict
follows the rule, recomputed here independently from the printed text; the
summary counts are the row verdicts counted; bad --out values are refused
with exit 2 naming the flag.

usage: reproduce_contracts.py RECKON WORKDIR
"""
import html.parser
import json
import math
import os
import shutil
import subprocess
import sys
import time
from decimal import Decimal, ROUND_HALF_UP

RECKON, WORK = sys.argv[1], sys.argv[2]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL", msg)


def run(args, timeout=600):
    return subprocess.run([RECKON] + args, capture_output=True, text=True, timeout=timeout)


out = os.path.join(WORK, "out")
t0 = time.monotonic()
p = run(["reproduce", "all", "--out", out, "--quiet"])
elapsed = time.monotonic() - t0
if p.returncode != 0:
    print("FAIL reproduce all:", p.stderr)
    sys.exit(1)
print(f"reproduce all took {elapsed:.1f} s wall")
report, doc_path = os.path.join(out, "report.html"), os.path.join(out, "reproduce.json")
for f in (report, doc_path):
    if not os.path.isfile(f) or os.path.getsize(f) == 0:
        fail(f"{f} not written")
if failures:
    sys.exit(1)
doc = json.load(open(doc_path))
if "report: " + report not in p.stdout:
    fail(f"stdout does not name the report: {p.stdout[:200]}")

# --- the embedded documents against the individual commands --------------------------------


def same(a, b, where):
    """Recursive equality, numbers to 1e-12 relative; returns the first difference or None."""
    if isinstance(a, bool) or isinstance(b, bool):
        return None if a == b else f"{where}: {a!r} != {b!r}"
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b)):
            return None
        return f"{where}: {a!r} != {b!r}"
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return f"{where}: keys differ {sorted(set(a) ^ set(b))}"
        for k in a:
            d = same(a[k], b[k], f"{where}/{k}")
            if d:
                return d
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{where}: {len(a)} != {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b)):
            d = same(x, y, f"{where}/{i}")
            if d:
                return d
        return None
    return None if a == b else f"{where}: {a!r} != {b!r}"


for name in ("hq", "sim", "stats"):
    c = run(["reproduce", name, "--json"])
    if c.returncode != 0:
        fail(f"reproduce {name} --json: {c.stderr}")
        continue
    d = same(doc[name], json.loads(c.stdout), "/" + name)
    if d:
        fail(f"reproduce.json differs from reproduce {name} --json at {d}")


def at(pointer):
    v = doc
    for part in pointer.split("/")[1:]:
        part = part.replace("~1", "/").replace("~0", "~")
        v = v[int(part)] if isinstance(v, list) else v[part]
    return v


# --- rows: their numbers, their verdicts, the counts ------------------------------------------


def verdict(ours, text):
    """The rule, independently: ours rounded half away from zero (decimal) to the printed decimals."""
    if ours is None or not math.isfinite(ours):
        return "not_reproduced"
    decimals = len(text.split(".")[1]) if "." in text else 0
    q = Decimal(1).scaleb(-decimals)
    # ours as the shortest decimal that round-trips, as the C++ scaling sees 0.235 (not 0.2349999...).
    # A tie within 1e-9 of a unit is a tie (2.12605 is 2.1260499999999998 in binary).
    a = Decimal(repr(ours))
    r = (a.copy_abs() + Decimal("1e-9") * q).quantize(q, rounding=ROUND_HALF_UP).copy_sign(a)
    units = abs((r - Decimal(text)) / q)
    return "reproduced" if units == 0 else "within_rounding" if units == 1 else "not_reproduced"


rows = doc["rows"]
chapters = {"A": 0, "3": 0, "5": 0, "F": 0}
bad_pointer = bad_verdict = 0
for r in rows:
    chapters[r["chapter"]] = chapters.get(r["chapter"], 0) + 1
    v = at(r["ours_pointer"])
    ours = v if isinstance(v, (int, float)) and not isinstance(v, bool) else None
    if (ours is None) != (r["ours"] is None) or (ours is not None and same(ours, r["ours"], "") is not None):
        bad_pointer += 1
        if bad_pointer <= 3:
            fail(f"row {r['item']}: ours {r['ours']} but {r['ours_pointer']} holds {v}")
    if r["published_pointer"] is not None and same(at(r["published_pointer"]), r["published"], "") is not None:
        fail(f"row {r['item']}: published {r['published']} but {r['published_pointer']} holds {at(r['published_pointer'])}")
    if float(r["published_text"]) != r["published"]:
        fail(f"row {r['item']}: published {r['published']} is not its text {r['published_text']}")
    if r["ours"] is not None and r["difference"] is not None and abs(r["ours"] - r["published"] - r["difference"]) > 1e-9:
        fail(f"row {r['item']}: difference {r['difference']} is not ours - published")
    expected = verdict(r["ours"], r["published_text"])
    documented = r["verdict"] == "within_rounding" and r["reason"] is not None
    if r["verdict"] != expected and not documented:
        bad_verdict += 1
        if bad_verdict <= 3:
            fail(f"row {r['item']}: verdict {r['verdict']}, the rule gives {expected} "
                 f"(ours {r['ours']!r}, printed {r['published_text']})")
    if r["verdict"] != "reproduced" and not r["reason"]:
        fail(f"row {r['item']}: {r['verdict']} without a reason (or 'no reason known')")
if bad_pointer or bad_verdict:
    fail(f"{bad_pointer} rows with a wrong pointer, {bad_verdict} with a verdict off the rule")
if any(n == 0 for n in chapters.values()):
    fail(f"a chapter has no rows: {chapters}")
# Each source contributes all its published numbers.
n_stats = sum(len(t["values"]) for t in doc["stats"]["descriptive"]) + sum(len(m["terms"]) for m in doc["stats"]["models"])
if chapters["F"] != n_stats:
    fail(f"Appendix F rows {chapters['F']} != {n_stats} published values and terms")
n_sim = sum(2 * len(v["points"]) for v in doc["sim"]["variants"])
if chapters["5"] != n_sim or n_sim != 48:
    fail(f"Tables 5.2-5.5 rows {chapters['5']} (source {n_sim}, expected 48)")
if chapters["3"] != 2 * len(doc["hq"]["points"]):
    fail(f"Chapter 3 rows {chapters['3']} != 2 x {len(doc['hq']['points'])} points")
if chapters["A"] != 24:
    fail(f"Tables A.1-A.2 rows {chapters['A']} != 8 + 16")
for c in doc["summary"]:
    mine = [r for r in rows if r["chapter"] == c["chapter"]]
    for key in ("reproduced", "within_rounding", "not_reproduced"):
        n = sum(1 for r in mine if r["verdict"] == key)
        if c[key] != n:
            fail(f"summary chapter {c['chapter']} {key} = {c[key]}, rows say {n}")
    if c["total"] != len(mine):
        fail(f"summary chapter {c['chapter']} total {c['total']} != {len(mine)} rows")
# Known values: Table A.1 reproduces to every printed digit (docs/airframe.md).
if any(r["verdict"] != "reproduced" for r in rows if r["table"] == "A.1"):
    fail("Table A.1 is not reproduced in full")
print("summary:", {c["chapter"]: (c["reproduced"], c["within_rounding"], c["not_reproduced"]) for c in doc["summary"]})

# --- the HTML --------------------------------------------------------------------------------


class Checker(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.figures, self.svgs_in_figures, self.external, self.scripts = [], 0, 0, [], 0
        self.text = []

    def handle_starttag(self, tag, attrs):
        if tag == "figure":
            self.figures += 1
        if tag == "svg" and "figure" in self.stack:
            self.svgs_in_figures += 1
        if tag == "script":
            self.scripts += 1
        for k, v in attrs:
            if k in ("src", "href", "xlink:href", "action", "data") and v and not v.startswith(("#", "data:")):
                self.external.append(f"<{tag} {k}={v}>")
            if k == "style" and v and "url(" in v and "url(#" not in v:
                self.external.append(f"<{tag} style={v}>")
        if tag in ("img", "link", "iframe", "object", "embed"):
            self.external.append(f"<{tag}> element")
        if tag not in ("br", "meta", "img", "input", "hr", "link", "path", "use", "rect", "circle", "line", "polyline",
                       "polygon", "ellipse", "stop", "image"):
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        for k, v in attrs:
            if k in ("src", "href", "xlink:href") and v and not v.startswith(("#", "data:")):
                self.external.append(f"<{tag} {k}={v}>")

    def handle_endtag(self, tag):
        if tag in self.stack:
            while self.stack and self.stack.pop() != tag:
                pass

    def handle_data(self, data):
        self.text.append(data)


text = open(report, encoding="utf-8").read()
ch = Checker()
ch.feed(text)
ch.close()
if ch.figures < 12 or ch.svgs_in_figures != ch.figures:
    fail(f"{ch.figures} figures, {ch.svgs_in_figures} with an inline SVG (expected every one, >= 12)")
if ch.external:
    fail(f"references off the page: {ch.external[:5]}")
if ch.scripts:
    fail(f"{ch.scripts} <script> elements")
if "http://" in text.replace("http://www.w3.org/", "") or "https://" in text:
    fail("a URL other than an XML namespace in the page")
body = " ".join(ch.text)
for section in ("Summary", "Verdict rule", "Tables A.1-A.2", "Chapter 3", "Tables 5.2-5.5", "Appendix F",
                "The Chapter 3 figures redrawn"):
    if section not in body:
        fail(f"report lacks the section '{section}'")
# The summary table in the page shows the JSON's counts.
for c in doc["summary"]:
    cells = f"{c['title']} {c['reproduced']} {c['within_rounding']} {c['not_reproduced']} {c['total']}"
    if cells not in " ".join(body.split()):
        fail(f"the page's summary row for chapter {c['chapter']} is not '{cells}'")

# --- bad input -------------------------------------------------------------------------------
afile = os.path.join(WORK, "a_file")
open(afile, "w").write("x")
for bad, why in ((afile, "a file"), (os.path.join(afile, "sub"), "a path through a file"),
                 ("/proc/reckon-reproduce-test", "an unwritable folder")):
    b = run(["reproduce", "all", "--out", bad, "--quiet"], timeout=60)
    if b.returncode != 2 or "--out" not in b.stderr:
        fail(f"--out {why}: exit {b.returncode}, stderr {b.stderr.strip()[:200]!r} (expected 2 naming --out)")
if os.path.exists("/proc/reckon-reproduce-test"):
    fail("/proc/reckon-reproduce-test was created")

print(f"reproduce_contracts: {len(rows)} rows, {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
