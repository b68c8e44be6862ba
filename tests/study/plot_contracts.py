"""--plot DIR on hq, simulate and sweep (issue 17 item 5): each writes its
figures as SVG and PNG, lists them under "plots" in its JSON, and the rest
of the document is the one printed without --plot; the SVG holds one curve
per delay asked for.

usage: plot_contracts.py RECKON WORKDIR SIM_EXAMPLES_DIR
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
import contract  # noqa: E402
from contract import fail, run_json, expect_error  # noqa: E402

contract.RECKON = sys.argv[1]
WORK, EXAMPLES = sys.argv[2], sys.argv[3]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)


def check(args, d, stems):
    plain = run_json(*args)
    drawn = run_json(*args, "--plot", d)
    files = drawn.pop("plots", None)
    if files is None:
        fail(f"{' '.join(args)} --plot: no 'plots' key")
        return
    if drawn != plain:
        fail(f"{' '.join(args)}: --plot changed the document")
    for stem in stems:
        for ext in ("svg", "png"):
            p = os.path.join(d, f"{stem}.{ext}")
            if p not in files or not os.path.isfile(p) or os.path.getsize(p) < 1000:
                fail(f"{' '.join(args)} --plot: {p} missing or empty (listed: {files})")
    return d


d = check(["hq", "bandwidth", "--aircraft", "utility-uav", "--delays", "0:0.2:0.1"], os.path.join(WORK, "bw"),
          ["bode", "nichols", "bandwidth_chart", "rating_vs_delay"])
if d:
    svg = open(os.path.join(d, "bode.svg")).read()
    for lab in ("+0 ms", "+100 ms", "+200 ms"):
        if lab not in svg:
            fail(f"bode.svg lacks the curve {lab}")
check(["hq", "neal-smith", "--aircraft", "utility-uav", "--delays", "0:0.1:0.1", "--compensator", "predictor"],
      os.path.join(WORK, "ns"), ["bode", "nichols", "neal_smith_chart", "rating_vs_delay"])
check(["hq", "ocm", "--aircraft", "utility-uav", "--delay", "0.1"], os.path.join(WORK, "ocm"), ["bode", "rating_vs_delay"])
exp = os.path.join(EXAMPLES, "kalman-1a.toml")
check(["simulate", exp, "--runs", "2"], os.path.join(WORK, "sim"), ["time_history"])
check(["sweep", exp, "--runs", "2", "--delays", "0:0.1:0.1"], os.path.join(WORK, "sweep"), ["rms_errors"])
blocker = os.path.join(WORK, "file")
open(blocker, "w").close()
expect_error(["hq", "bandwidth", "--aircraft", "utility-uav", "--plot", os.path.join(blocker, "sub")], "plot", "file")
contract.finish("plot_contracts")
