#!/usr/bin/env python3
"""The installed package, used as a stranger would (issue 12 item 8).

Installs the build into a fresh prefix (cmake --install), configures and
builds tests/install/consumer against it with find_package(reckon), runs the
consumer and compares its Bandwidth of the utility UAV with what
`reckon hq bandwidth --aircraft utility-uav --json` prints, both read live.
Also checks that the consumer reads the installed data catalogue (not the
source tree), that $RECKON_DATA_DIR still overrides it, and that nothing the
consumer compiles comes from the source tree.

usage: check_install.py CMAKE BUILD_DIR WORK_DIR CONSUMER_SRC RECKON SOURCE_DIR CXX_COMPILER
"""
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path


def run(cmd, env=None, check=True):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=env)
    if check and r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(map(str, cmd))} exited {r.returncode}\n{r.stdout[-4000:]}\n{r.stderr[-4000:]}")
    return r


def close(a, b, rel=1e-12):
    return abs(a - b) <= rel * max(abs(a), abs(b))


def main():
    cmake, build, work, consumer, reckon, source, cxx = sys.argv[1:8]
    work = Path(work)
    shutil.rmtree(work, ignore_errors=True)
    prefix, cbuild = work / "prefix", work / "build"
    failures = []

    run([cmake, "--install", build, "--prefix", prefix])
    configs = sorted(prefix.glob("lib*/**/cmake/reckon/reckonConfig.cmake"))
    cfg = configs[0].parent if configs else prefix / "lib" / "cmake" / "reckon"
    for f in ("reckonConfig.cmake", "reckonConfigVersion.cmake", "reckonTargets.cmake"):
        if not (cfg / f).is_file():
            failures.append(f"{cfg / f} not installed")
    for h in ("lti/state_space.h", "hq/bandwidth.h", "common/data_dir.h", "airframe/catalogue.h"):
        if not (prefix / "include" / "reckon" / h).is_file():
            failures.append(f"header {h} not installed under include/reckon")
    if not (prefix / "share" / "reckon" / "data" / "aircraft" / "utility-uav.toml").is_file():
        failures.append("data/aircraft/utility-uav.toml not installed under share/reckon/data")

    env = dict(os.environ)
    env.pop("RECKON_DATA_DIR", None)
    launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"] if shutil.which("ccache") else []
    run([cmake, "-S", consumer, "-B", cbuild, f"-DCMAKE_PREFIX_PATH={prefix}", f"-DCMAKE_CXX_COMPILER={cxx}",
         "-DCMAKE_BUILD_TYPE=Release", *launcher], env=env)
    run([cmake, "--build", cbuild, "-j2"], env=env)

    # The consumer's compiles see the installed headers, not the tree's src/.
    tree_src = str(Path(source).resolve() / "src")
    for entry in json.loads((cbuild / "compile_commands.json").read_text()):
        if tree_src in entry["command"]:
            failures.append(f"consumer compile of {entry['file']} refers to {tree_src}")
    link_txt = (cbuild / "CMakeFiles" / "bandwidth_of_uav.dir" / "link.txt").read_text()
    libs = re.findall(r"\S*libreckon_\w+\.a", link_txt)
    if not libs:
        failures.append("consumer links no reckon library")
    for lib in libs:
        if not Path(lib).resolve().is_relative_to(prefix.resolve()):
            failures.append(f"consumer links {lib}, not a library of the install prefix")

    exe = cbuild / "bandwidth_of_uav"
    got = json.loads(run([exe], env=env).stdout)
    installed_data = (prefix / "share" / "reckon" / "data").resolve()
    if Path(got["data_dir"]).resolve() != installed_data:
        failures.append(f"consumer read data from {got['data_dir']}, not the installed {installed_data}")

    ref = json.loads(run([reckon, "hq", "bandwidth", "--aircraft", "utility-uav", "--json"]).stdout)
    point = ref["points"][0]
    if point["delay_s"] != 0:
        failures.append(f"reckon's first point is at delay {point['delay_s']}, not the baseline")
    for key in ("omega_bw_rad_s", "tau_p_s"):
        a, b = got[key], point[key]
        if a is None or b is None or not close(a, b):
            failures.append(f"{key}: consumer {a} vs reckon hq bandwidth {b}")
    if not failures:
        print(f"consumer omega_bw {got['omega_bw_rad_s']:.6f} rad/s, tau_p {got['tau_p_s']:.6f} s "
              f"= reckon hq bandwidth; data from {got['data_dir']}")

    # $RECKON_DATA_DIR overrides the installed folder: an empty one has no aircraft.
    empty = work / "empty-data"
    empty.mkdir()
    over = run([exe], env={**env, "RECKON_DATA_DIR": str(empty)}, check=False)
    if over.returncode == 0 or str(empty) not in over.stderr:
        failures.append(f"$RECKON_DATA_DIR={empty} did not override the installed data: "
                        f"exit {over.returncode}, {over.stdout} {over.stderr}")

    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
