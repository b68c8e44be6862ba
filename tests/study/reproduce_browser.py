"""`reckon reproduce all`'s report in a real browser (issue 17 item 4), with the
study browser test's harness and conventions (browser_harness.py): headless
Chromium loads DIR/report.html from the file system; no console messages,
the DOM holds every figure as an SVG element and the summary table, and the
screenshot is not blank.

usage: reproduce_browser.py RECKON WORKDIR   (exit 77, skipped, without chromium)
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser_harness  # noqa: E402

RECKON, WORK = sys.argv[1], sys.argv[2]
browser = browser_harness.browser_or_skip()
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
out = os.path.join(WORK, "reproduce")
p = subprocess.run([RECKON, "reproduce", "all", "--out", out, "--quiet"], capture_output=True, text=True, timeout=600)
if p.returncode != 0:
    print("FAIL reckon reproduce all:", p.stderr)
    sys.exit(1)
report = os.path.join(out, "report.html")
with open(report, encoding="utf-8") as fh:
    figures = fh.read().count("<figure>")

failures, dom, shot = browser_harness.load(browser, report, WORK)
dom_svgs = len(re.findall(r"<svg\b", dom))
if dom_svgs != figures or figures < 12:
    failures.append(f"browser DOM holds {dom_svgs} SVG elements for {figures} figures (expected >= 12)")
for text in ("The thesis reproduced", "Verdict rule", "Tables A.1-A.2", "Appendix F"):
    if text not in dom:
        failures.append(f"browser DOM lacks '{text}'")
if 'id="summary"' not in dom:
    failures.append("browser DOM lacks the summary table")

for f in failures:
    print("FAIL", f)
print(f"reproduce_browser: {len(failures)} failure(s), screenshot {shot}")
sys.exit(1 if failures else 0)
