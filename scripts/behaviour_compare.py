#!/usr/bin/env python3
"""Compares two behaviour snapshots (scripts/behaviour_snapshot.sh).

Prints, per file, "identical" or every JSON key (path) whose value differs,
with the largest relative difference of its numbers; CSV files are compared
cell by cell. Exit 1 when any difference exceeds --rtol (default 0: byte
identity is expected unless a shared routine replaced a copy)."""
import argparse, json, math, os, sys


def walk(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append((path + "/" + k, "missing on one side", math.inf))
            else:
                walk(a[k], b[k], path + "/" + k, out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append((path, f"length {len(a)} vs {len(b)}", math.inf))
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", out)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if a != b:
            rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
            out.append((path, f"{a!r} vs {b!r}", rel))
    elif a != b:
        out.append((path, f"{a!r} vs {b!r}", math.inf))


def csv_cells(p):
    rows = []
    for line in open(p):
        rows.append([float(c) if c.replace('.', '', 1).replace('-', '').replace('e', '').replace('+', '').isdigit() else c
                     for c in line.rstrip("\n").split(",")])
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--rtol", type=float, default=0.0)
    a = ap.parse_args()
    worst = 0.0
    for name in sorted(set(os.listdir(a.before)) | set(os.listdir(a.after))):
        pa, pb = os.path.join(a.before, name), os.path.join(a.after, name)
        if not (os.path.exists(pa) and os.path.exists(pb)):
            print(f"{name}: only on one side"); worst = math.inf; continue
        if open(pa, "rb").read() == open(pb, "rb").read():
            print(f"{name}: identical"); continue
        diffs = []
        if name.endswith(".json"):
            walk(json.load(open(pa)), json.load(open(pb)), "", diffs)
        else:
            walk(csv_cells(pa), csv_cells(pb), "", diffs)
        m = max((d[2] for d in diffs), default=0.0)
        worst = max(worst, m)
        print(f"{name}: {len(diffs)} values differ, max relative {m:.3g}")
        for d in sorted(diffs, key=lambda d: -d[2])[:15]:
            print(f"    {d[0]}: {d[1]} (rel {d[2]:.3g})")
    sys.exit(1 if worst > a.rtol else 0)


if __name__ == "__main__":
    main()
