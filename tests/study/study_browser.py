"""The study report in a real browser (issue 17 item 8): Debian's Chromium,
headless, loads report.html from the file system with logging on stderr;
the page logs nothing to the console, the DOM it builds holds every figure
as an SVG element, and the screenshot is not blank (browser_harness.py).

usage: study_browser.py RECKON WORKDIR   (exit 77, skipped, without chromium)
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
out = os.path.join(WORK, "study")
p = subprocess.run([RECKON, "study", "--delays", "0:0.2:0.1", "--runs", "2", "--out", out, "--quiet"],
                   capture_output=True, text=True, timeout=600)
if p.returncode != 0:
    print("FAIL reckon study:", p.stderr)
    sys.exit(1)
report = os.path.join(out, "report.html")
with open(report, encoding="utf-8") as fh:
    figures = fh.read().count("<figure>")

failures, dom, _ = browser_harness.load(browser, report, WORK)
dom_svgs = len(re.findall(r"<svg\b", dom))
if dom_svgs != figures or figures < 9:
    failures.append(f"browser DOM holds {dom_svgs} SVG elements for {figures} figures")
if "How much delay can utility-uav stand?" not in dom:
    failures.append("browser DOM lacks the report's heading")

for f in failures:
    print("FAIL", f)
print(f"study_browser: {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
