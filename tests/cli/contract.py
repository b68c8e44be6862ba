"""What every command-line contract test here needs: run reckon, read its one
JSON document, expect a one-line error naming the field, collect failures.

Usage in a test script (its folder is on sys.path when run as a script):

    import contract
    from contract import failures, fail, run, run_json, expect_error, close
    contract.RECKON = sys.argv[1]
    ...
    contract.finish("sim_contracts")
"""
import json
import os
import subprocess
import sys

RECKON = None  # path of the reckon binary, set by the test script
TIMEOUT_S = 300
failures = []


def fail(what):
    failures.append(what)


def run(*args, expect_ok=True):
    p = subprocess.run([RECKON, *args], capture_output=True, text=True, timeout=TIMEOUT_S)
    if expect_ok and p.returncode != 0:
        fail(f"{' '.join(args)}: exit {p.returncode}: {p.stderr.strip()}")
    return p


def run_json(*args):
    """Runs with --json; the parsed document, or {} (and a failure) if stdout is not one."""
    p = run(*args, "--json")
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError as e:
        fail(f"{' '.join(args)} --json: stdout is not one JSON document ({e}): {p.stdout[:200]!r}")
        return {}


def expect_error(args, *must_contain):
    """Bad input: non-zero exit (not a signal), exactly one stderr line holding
    every string of must_contain (the field and the value), nothing on stdout."""
    p = run(*args, expect_ok=False)
    lines = [l for l in p.stderr.strip().splitlines() if l]
    if p.returncode == 0:
        fail(f"{' '.join(args)}: expected failure, got exit 0")
    elif p.returncode < 0:
        fail(f"{' '.join(args)}: crashed with signal {-p.returncode}")
    elif len(lines) != 1:
        fail(f"{' '.join(args)}: expected one error line, got {lines!r}")
    else:
        for s in must_contain:
            if s not in lines[0]:
                fail(f"{' '.join(args)}: error line {lines[0]!r} lacks {s!r}")
    if p.stdout.strip():
        fail(f"{' '.join(args)}: printed on stdout despite the error: {p.stdout[:100]!r}")


def write_file(folder, name, text):
    """Writes an input file for a test; returns its path."""
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def close(a, b, rtol=1e-9, atol=0.0):
    return abs(a - b) <= rtol * max(1.0, abs(b)) + atol


def finish(name):
    """Prints every failure (also those a script appended to `failures`
    itself) and exits non-zero if there was one."""
    for f in failures:
        print("FAIL", f)
    print(f"{name}: {len(failures)} failure(s)")
    sys.exit(1 if failures else 0)
