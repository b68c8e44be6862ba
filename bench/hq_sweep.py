#!/usr/bin/env python3
"""The issue-15 Bandwidth sweep, timed: 40 generated models (seeded, stable,
n = 2..9, half with a free integrator, pilot's sign stated) x 41 added delays
(0:0.4:0.01 s), one `reckon hq bandwidth --json` process per model, for each
reckon binary given; with --octave, the same 40 x 41 points in GNU Octave
(control package, tests/octave/hq_oracle.m's method: freqresp on a
12001-point grid, unwrap, fzero) in one Octave process. Prints wall and CPU
seconds per tool. Results: docs/performance.md.
  bench/hq_sweep.py WORKDIR RECKON [RECKON ...] [--octave[=N]]  (N: the first N models only)"""
import json, os, random, resource, subprocess, sys, time


def models(work):
    rng = random.Random(15)
    paths = []
    for i in range(40):
        n = 2 + i % 8
        while True:
            A = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(n)]
            for k in range(n):
                A[k][k] -= 2.5 + n * 0.6  # diagonal dominance: stable
            B = [[rng.gauss(0, 1)] for _ in range(n)]
            C = [[rng.gauss(0, 1) for _ in range(n)]]
            break
        if i % 2 == 0:  # theta from q: a free integrator
            A = [row + [0.0] for row in A] + [C[0] + [0.0]]
            B = B + [[0.0]]
            C = [[0.0] * n + [1.0]]
        doc = {"name": f"sweep{i}", "sign": "pilot", "A": A, "B": B, "C": C, "D": [[0.0]], "delay_s": 0.0}
        p = os.path.join(work, f"sweep{i}.json")
        json.dump(doc, open(p, "w"))
        paths.append(p)
    return paths


def timed(cmds):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    for c in cmds:
        subprocess.run(c, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--octave")]
    n_octave = 40
    for a in sys.argv[1:]:
        if a.startswith("--octave="):
            n_octave = int(a.split("=")[1])
    work, binaries = args[0], args[1:]
    os.makedirs(work, exist_ok=True)
    paths = models(work)
    for b in binaries:
        wall, cpu = timed([[b, "hq", "bandwidth", "--model", p, "--delays", "0:0.4:0.01", "--json"] for p in paths])
        print(f"{b}: 40 x 41 points in {wall:.3f} s wall, {cpu:.3f} s CPU ({1e3 * cpu / 1640:.3f} ms CPU per point)")
        help_text = subprocess.run([b, "hq", "bandwidth", "--help"], capture_output=True, text=True).stdout
        if "repeat it" in help_text:  # --model repeatable: one process for all 40
            many = [b, "hq", "bandwidth", "--delays", "0:0.4:0.01", "--json"]
            for p in paths:
                many += ["--model", p]
            wall, cpu = timed([many])
            print(f"{b} (one process, --model x 40): {wall:.3f} s wall, {cpu:.3f} s CPU ({1e3 * cpu / 1640:.3f} ms per point)")
    if any(a.startswith("--octave") for a in sys.argv[1:]):
        here = os.path.dirname(os.path.abspath(__file__))
        script = os.path.join(work, "sweep.m")
        oracle = open(os.path.join(here, "..", "tests", "octave", "hq_oracle.m")).read()
        funcs = oracle[oracle.index("% G(jw) with the exact delay"):oracle.index("function v = field_or_nan")]
        with open(script, "w") as f:
            f.write("1;\npkg load control;\n" + funcs)
            f.write("files = glob('%s/sweep*.json');\nfiles = files(1:%d);\n" % (work, n_octave))
            f.write("for i = 1:numel(files)\n  m = jsondecode(fileread(files{i}));\n"
                    "  sys = ss(m.A, m.B, m.C, m.D);\n"
                    "  for tau = 0:0.01:0.4\n    q = octave_bandwidth(sys, tau);\n  end\nend\n")
        wall, cpu = timed([["octave", "--no-gui", "-q", script]])
        print(f"octave: {n_octave} x 41 points in {wall:.3f} s wall, {cpu:.3f} s CPU "
              f"({1e3 * cpu / (41 * n_octave):.3f} ms CPU per point)")


main()
