"""Property-based command-line fuzzing (issue 16 item 6): every leaf command
of reckon, its options read from its own --help, run with generated bad
values and bad files. Properties, for every invocation:

  - it ends within TIME_LIMIT_S;
  - exit 0, 2 or 3 (never 1, never a signal);
  - on failure: exactly one stderr line of at most 300 characters, nothing
    on stdout but what came before the error;
  - stdout never holds nan or inf as a number.

    cli_fuzz.py RECKON [--seconds S] [--seed N] [--verbose]

The run is bounded by --seconds (default 60); the seed makes it repeatable
and is printed so a failure can be rerun.
"""
import argparse
import os
import random
import re
import resource
import subprocess
import sys
import tempfile
import time

TIME_LIMIT_S = 10
MEMORY_LIMIT_BYTES = 4 << 30
NONNUMBER = re.compile(r"(?<![A-Za-z_])[-+]?(nan|inf|infinity)(?![A-Za-z_])", re.IGNORECASE)
OPTION_LINE = re.compile(r"^\s+(--[a-z0-9-]+)(?:,\s*-\w)?\s+([A-Z:]+)?")

# Good values for the options a command requires, so that a bad value of
# another option is what the run tests (not a missing flag).
GOOD_VALUES = {"--aircraft": "utility-uav", "--delay": "0.1", "--t": "0,0.5,1", "--w": "1,2", "--rate": "30",
               "--value": "rating", "--by": "config", "--to": "127.0.0.1:9", "--message": "HEARTBEAT",
               "--measure": "theta", "--q": "0.01", "--r": "0.03", "--port": "0", "--compare": "config=A,B"}

# Values that have broken command lines before: blanks, non-numbers,
# overflow, denormals, huge counts, control characters, long text.
BAD_VALUES = ["", " ", "nan", "-nan", "inf", "-inf", "1e999", "-1e999", "1e308", "-1e308", "1e-320", "-1", "0",
              "2147483648", "9223372036854775808", "-9223372036854775809", "abc", "1,", ",", "1:2", "0:1:1e-9",
              "1e6", "3x", "0x10", "\n", "a\nb", "\x01\x7f", "x" * 5000, "-", "--", "1e-300", "1,1e300",
              "predictor:delay=1e308", "predictor:washout=1e-300", "tf:num=1;den=0", "ss:/nonexistent.json",
              "square:0:0.1:1e-9", "255.255.255.255:9", "127.0.0.1:0", "ramp:0:1:0"]

# Options that need a value for the command to get past parsing, and
# bounded run times for the commands that serve until stopped.
BASE_ARGS = {
    "link listen": ["--port", "0", "--timeout", "0.5"],
    "link relay": ["--listen", "0", "--forward", "127.0.0.1:9", "--duration", "0.5"],
    "link send": ["--to", "127.0.0.1:9", "--message", "HEARTBEAT"],
    # A whole study runs for tens of seconds by design; one delay point and one
    # compensator (about 3 s) keep a valid run within TIME_LIMIT_S, so a bad
    # value of every other option is what the run tests.
    "study": ["--delays", "0:0:1", "--runs", "2", "--compensators", "leadlag"],
}
# A real port number picks a real port; --count of `link send` is how long it
# runs by design (a million messages at 10 Hz is a day), like --duration.
SKIP = {"link listen --port", "link relay --listen", "link send --count"}


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))


# Where the fuzzed commands run: output folders named by bad values
# ("-nan/", "1,/") land in a temporary folder, never in the source tree.
WORK_DIR = None


def run(reckon, args):
    t0 = time.monotonic()
    try:
        p = subprocess.run([reckon, *args], capture_output=True, timeout=TIME_LIMIT_S, preexec_fn=limit_memory,
                           stdin=subprocess.DEVNULL, cwd=WORK_DIR)
    except subprocess.TimeoutExpired:
        return None, "", "", TIME_LIMIT_S
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), time.monotonic() - t0


def help_text(reckon, path):
    rc, out, err, _ = run(reckon, [*path, "--help"])
    return out if rc == 0 else ""


def leaf_commands(reckon, path=()):
    """[(path, [(option, type)])] for every command without subcommands."""
    text = help_text(reckon, list(path))
    subs, options, section = [], [], None
    for line in text.splitlines():
        if line.startswith("Subcommands:"):
            section = "subs"
            continue
        if line.startswith("Options:") or line.startswith("Positionals:"):
            section = "options" if line.startswith("Options") else "positionals"
            continue
        if section == "subs":
            m = re.match(r"^\s+([a-z0-9-]+)\s", line)
            if m:
                subs.append(m.group(1))
        elif section == "options":
            m = OPTION_LINE.match(line)
            if m and m.group(1) not in ("--help", "--version"):
                options.append((m.group(1), (m.group(2) or "FLAG").strip(), "REQUIRED" in line))
    leaves = []
    if path and options:
        leaves.append((list(path), options))
    for s in subs:
        leaves.extend(leaf_commands(reckon, (*path, s)))
    return leaves


def bad_files(d):
    def w(name, data, binary=False):
        p = os.path.join(d, name)
        with open(p, "wb" if binary else "w") as f:
            f.write(data)
        return p
    return [
        w("deep.json", '{"A": ' + "[" * 20000 + "]" * 20000 + "}"),
        w("huge_number.json", '{"A": [[1e999]], "B": [[1]], "C": [[1]]}'),
        w("zero.json", '{"A": [[0]], "B": [[0]], "C": [[0]]}'),
        w("nan.toml", "[experiment]\nruns = nan\n"),
        w("deep.toml", "a = " + "[" * 5000 + "]" * 5000 + "\n"),
        w("binary.bin", bytes(range(256)) * 40, binary=True),
        w("empty", ""),
        w("header_only.csv", "config,delay_ms,rating\n"),
        d,  # a folder where a file is expected
        "/dev/null",
        "/nonexistent/file",
    ]


def check(reckon, args, verbose):
    rc, out, err, dt = run(reckon, args)
    shown = " ".join(repr(a)[:40] for a in args)
    if rc is None:
        return f"{shown}: did not end within {TIME_LIMIT_S} s"
    problems = []
    lines = err.splitlines()
    if rc not in (0, 2, 3):
        problems.append(f"exit {rc}")
    if rc != 0:
        if len(lines) != 1:
            problems.append(f"{len(lines)} stderr lines")
        elif len(lines[0]) > 300:
            problems.append(f"an error line of {len(lines[0])} characters")
    # A value of ours echoed back (a folder named "-nan") is a name, not a
    # number the program computed.
    echoed = out
    for a in args:
        if len(a) >= 3 and NONNUMBER.search(a):
            echoed = echoed.replace(a, "")
    if NONNUMBER.search(echoed):
        problems.append("nan/inf on stdout: " + NONNUMBER.search(echoed).group(0))
    if verbose:
        print(f"[{rc} {dt:.1f}s] {shown}: {err.strip()[:150]!r}")
    return f"{shown}: {', '.join(problems)}; stderr {err[:160]!r}" if problems else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("reckon")
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--seed", type=int, default=int(os.environ.get("RECKON_FUZZ_SEED", "0")) or random.randrange(1 << 30))
    ap.add_argument("--verbose", action="store_true")
    a = ap.parse_args()
    a.reckon = os.path.abspath(a.reckon)  # the commands run in a temporary folder
    rng = random.Random(a.seed)
    print(f"cli_fuzz: seed {a.seed}, {a.seconds:.0f} s")
    leaves = leaf_commands(a.reckon)
    if len(leaves) < 20:
        print(f"cli_fuzz: only {len(leaves)} leaf commands found in --help; the help format changed?")
        sys.exit(1)
    failures, runs = [], 0
    deadline = time.monotonic() + a.seconds
    global WORK_DIR
    with tempfile.TemporaryDirectory() as d:
        WORK_DIR = os.path.join(d, "cwd")
        os.makedirs(WORK_DIR)
        files = bad_files(d)
        good_data = os.path.join(d, "ratings.csv")
        with open(good_data, "w") as f:
            f.write("config,delay_ms,rating\nA,0,2\nA,0,3\nB,0,4\nB,0,5\nA,100,3\nA,100,4\nB,100,5\nB,100,6\n")
        # First every option of every command once (coverage), then random
        # combinations until the time is up.
        plan = [(path, [opt]) for path, opts in leaves for opt in opts]
        rng.shuffle(plan)
        while time.monotonic() < deadline:
            if plan:
                path, chosen = plan.pop()
            else:
                path, opts = rng.choice(leaves)
                chosen = rng.sample(opts, k=min(len(opts), rng.randint(1, 3)))
            key = " ".join(path)
            args = [*path, *BASE_ARGS.get(key, [])]
            fuzzed = {o for o, _, _ in chosen}
            for opt, _, required in dict(leaves_dict(leaves))[key]:
                if required and opt not in fuzzed and opt not in args and opt in GOOD_VALUES:
                    args += [opt, GOOD_VALUES[opt].replace("DATA", good_data)]
            for opt, kind, _ in chosen:
                if f"{key} {opt}" in SKIP or opt in BASE_ARGS.get(key, []):
                    continue
                if kind == "FLAG":
                    args.append(opt)
                    continue
                pool = files if rng.random() < 0.3 else BAD_VALUES
                args += [opt, rng.choice(pool)]
            if rng.random() < 0.5 and "--aircraft" not in args and "--model" not in fuzzed and \
                    "--aircraft" in [o for o, _, _ in dict(leaves_dict(leaves))[key]]:
                args += ["--aircraft", "utility-uav"]
            if "--data" in [o for o, _, _ in dict(leaves_dict(leaves))[key]] and "--data" not in fuzzed and rng.random() < 0.7:
                args += ["--data", good_data]
            f = check(a.reckon, args, a.verbose)
            runs += 1
            if f:
                failures.append(f)
    for f in failures:
        print("FAIL", f)
    print(f"cli_fuzz: {runs} invocations of {len(leaves)} commands, {len(failures)} failures (seed {a.seed})")
    sys.exit(1 if failures else 0)


def leaves_dict(leaves):
    return [(" ".join(p), o) for p, o in leaves]


if __name__ == "__main__":
    main()
