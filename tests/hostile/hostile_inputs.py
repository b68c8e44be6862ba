"""Issue 16's classes of bad input, one or more examples each, run against
the reckon binary: every one must end within the time limit with exit 2 or
3, exactly one stderr line of at most 300 characters, and no nan/inf on
stdout (the README's contract).

    hostile_inputs.py RECKON [--verbose]
"""
import os
import re
import resource
import subprocess
import sys
import tempfile

TIME_LIMIT_S = 10
MEMORY_LIMIT_BYTES = 4 << 30  # a hang that eats memory fails fast instead
NONNUMBER = re.compile(r"(?<![A-Za-z_])[-+]?(nan|inf|infinity)(?![A-Za-z_])", re.IGNORECASE)


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))


def write(d, name, text, binary=False):
    p = os.path.join(d, name)
    with open(p, "wb" if binary else "w") as f:
        f.write(text)
    return p


def cases(d):
    """(args, what it tests). Files are written into d."""
    deep = write(d, "deep.json", '{"A": ' + "[" * 100000 + "]" * 100000 + "}")
    zero = write(d, "zero.json", '{"A": [[0]], "B": [[0]], "C": [[0]]}')
    zero_gain = write(d, "zero_gain.json", '{"A": [[-1, 0], [1, 0]], "B": [[0], [0]], "C": [[0, 1]]}')
    huge_num = write(d, "huge.json", '{"A": [[1e999]], "B": [[1]], "C": [[1]]}')
    unstable = write(d, "unstable.json", '{"A": [[1000]], "B": [[1]], "C": [[1]]}')
    garbage = write(d, "garbage.bin", bytes(range(256)) * 20, binary=True)
    newline_name = "utility\nuav"
    exp = "src/sim/examples/baseline-1a.toml"
    base = open(exp).read()
    long_exp = write(d, "long.toml", base.replace("runs = 20", "runs = 20\nduration_s = 1e12", 1))
    runs_exp = write(d, "runs.toml", base.replace("runs = 20", "runs = 50000000", 1))
    gust_exp = write(d, "gust.toml", re.sub(r"\[gust\][^\[]*", "[gust]\npeak_ft_s = 1e300\n\n", base))
    stats_data = write(d, "stats.csv", "config,delay_ms,rating\nA,100,1e308\nA,100,2\nB,100,3\nB,100,4\n")
    sweep_bad = write(d, "sweep_bad.json", '{"points": 3, "grid": {"delays_s": 1}, "shard": 1}')
    garbage_dir = os.path.join(d, "garbage_dir")
    os.makedirs(garbage_dir, exist_ok=True)
    for n in ("table_3_1.csv", "table_3_2.csv", "a.csv"):
        write(garbage_dir, n, "x,y\n\x01\x02,zz\n")
    a_file = write(d, "plain_file", "x")
    return [
        (["model", "show", "--model", deep], "class 1: deep JSON"),
        (["freq", "--model", zero, "--w", "1"], "class 2: all-zero model in freq"),
        (["hq", "bandwidth", "--model", zero_gain], "class 2: zero-gain Bandwidth"),
        (["hq", "ocm", "--aircraft", "utility-uav", "--delay", "1e6"], "class 2: OCM huge delay"),
        (["design", "predictor", "--aircraft", "utility-uav", "--delay", "1e6"], "class 2: predictor huge delay"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--compensator", "predictor:washout=1e-300"], "class 2: tiny washout"),
        (["simulate", long_exp], "class 2: 1e12 s duration"),
        (["reproduce", "sim", "--pilot-delay", "1e308"], "class 2: 1e308 pilot delay"),
        (["simulate", exp, "--runs", "50000000"], "class 2: runs beyond the file's bound"),
        (["hq", "neal-smith", "--aircraft", "utility-uav", "--delays", "0:1:1e-6"], "class 2: a million grid points"),
        (["model", "show", "--model", huge_num], "class 3: 1e999 in a model"),
        (["simulate", exp, "--runs", "2000000000"], "class 3: bad_alloc runs"),
        (["sweep", "merge", sweep_bad], "class 3: malformed sweep shard"),
        (["reproduce", "sim", "--plots", a_file], "class 3: --plots at a file"),
        (["reproduce", "stats", "--figures", a_file], "class 3: --figures at a file"),
        (["link", "send", "--to", "255.255.255.255:9", "--message", "HEARTBEAT"], "class 3: broadcast send"),
        (["freq", "--model", zero_gain, "--w", "1"], "class 4: freq of zero gain"),
        (["freq", "--aircraft", "utility-uav", "--w", "1e-320"], "class 4: denormal frequency"),
        (["freq", "--aircraft", "utility-uav", "--w", "1,1e300"], "class 4: huge frequency"),
        (["freq", "--aircraft", "utility-uav", "--w", "1", "--delay", "1e308"], "class 4: huge delay in freq"),
        (["lti", "step", "--model", unstable, "--t", "0,1,10"], "class 4: step of an unstable model"),
        (["lti", "c2d", "--model", unstable, "--rate", "0.001"], "class 4: c2d of an unstable model at a low rate"),
        (["predictor", "--model", unstable, "--delay", "10"], "class 4: predictor of an unstable model"),
        (["design", "predictor", "--aircraft", "utility-uav", "--delay", "0.2", "--rate", "nan"], "class 5: rate nan"),
        (["design", "predictor", "--aircraft", "utility-uav", "--delay", "0.2", "--rate", "-1"], "class 5: rate -1"),
        (["design", "predictor", "--aircraft", "utility-uav", "--delay", "0.2", "--rate", "0"], "class 5: rate 0"),
        (["simulate", exp, "--runs", "-1"], "class 5: runs -1"),
        (["simulate", exp, "--runs", "0"], "class 5: runs 0"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--delay", ""], "class 5: empty delay"),
        (["lti", "step", "--aircraft", "utility-uav", "--t", " "], "class 5: blank t"),
        (["simulate", exp, "--csv", "/dev/full"], "class 5: write to a full disk"),
        (["reproduce", "hq", "--data-dir", garbage_dir], "class 5: garbage data dir"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--compensator", "ss:" + os.path.join(d, "missing.json")], "class 6: missing compensator file"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--compensator", "predictor:washout=1e-300"], "class 2: tiny washout in the spec"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--compensator", "predictor:delay=1e308"], "class 6: predictor delay 1e308"),
        (["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "1e308"], "class 6: sensitivity delay 1e308"),
        (["model", "show", "--aircraft", newline_name], "class 6: newline in a name"),
        (["stats", "describe", "--data", garbage, "--value", "rating"], "class 6: binary data file"),
        (["stats", "describe", "--data", stats_data, "--value", "rating", "--by", "config"], "class 4: a value of 1e308 in stats"),
        (["stats", "chi2", "--data", stats_data, "--value", "rating", "--compare", "config=A,B", "--by", "delay_ms"], "class 4: chi2 of 1e308"),
        (["simulate", runs_exp], "class 2: 50,000,000 runs in the file"),
        (["simulate", gust_exp], "class 4: a 1e300 ft/s gust"),
        (["link", "relay", "--listen", "47919", "--forward", "127.0.0.1:9", "--delay", "square:0:0.1:1e-9", "--duration", "0.5"], "class 2: square profile 1e-9 s"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "abc"], "class 7: unconvertible value"),
        (["hq", "bandwidth", "--no-such-flag"], "class 7: unknown flag"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--aircraft", "vra-86"], "class 7: repeated option"),
        (["hq", "bandwidth", "--aircraft", "utility-uav", "--model", zero], "class 7: excluded combination"),
        (["stats", "ttest"], "class 7: missing required flag"),
    ]


def check(reckon, args, what, verbose):
    try:
        p = subprocess.run([reckon, *args], capture_output=True, timeout=TIME_LIMIT_S, preexec_fn=limit_memory)
    except subprocess.TimeoutExpired:
        return f"{what}: {args}: did not end within {TIME_LIMIT_S} s"
    out = p.stdout.decode("utf-8", "replace")
    err = p.stderr.decode("utf-8", "replace")
    lines = err.splitlines()
    problems = []
    if p.returncode not in (2, 3):
        problems.append(f"exit {p.returncode}")
    if len(lines) != 1:
        problems.append(f"{len(lines)} stderr lines")
    elif len(lines[0]) > 300:
        problems.append(f"error line of {len(lines[0])} chars")
    if NONNUMBER.search(out):
        problems.append("nan/inf on stdout")
    if verbose:
        print(f"[{p.returncode}] {what}: {err.strip()[:200]!r}")
    if problems:
        return f"{what}: {[a[:60] for a in args]}: {', '.join(problems)}; stderr {err[:200]!r}"
    return None


def main():
    reckon = sys.argv[1]
    verbose = "--verbose" in sys.argv
    with tempfile.TemporaryDirectory() as d:
        failures = [f for f in (check(reckon, a, w, verbose) for a, w in cases(d)) if f]
    for f in failures:
        print("FAIL", f)
    print(f"hostile_inputs: {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
