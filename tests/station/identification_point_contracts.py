"""Identification points of a session (issue 18 item 2): reckon-station
--headless flies examples/sessions/identification.toml; each
[[objective.identification]] is a test point of kind "identification",
flown first, with no pilot in the loop, recorded as any pass (samples,
telemetry, metrics) and never rated, while the session's rated point still is.
Each pass's elevator column is the generator's signal (written again here:
the input 150 ms later through the uplink, one stick sample after it acts,
less the aircraft's 0.25 deg dead zone)
and its pitch (theta_D, the pitch the display showed) is `reckon simulate`'s
of an experiment with the same [input] at the same frames, to the CSV's 10
printed digits.

Usage: identification_point_contracts.py RECKON_STATION RECKON EXAMPLES_DIR
"""
import csv
import json
import os
import sqlite3
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
import contract  # noqa: E402
from contract import fail  # noqa: E402

STATION, RECKON, EXAMPLES = sys.argv[1:4]
tmp = tempfile.mkdtemp(prefix="identification-point-contracts-")
inputs = {"W1-RP1-id1": ("doublet", 2.0, 0.3, 1.0), "W1-RP1-id2": ("3211", 2.0, 0.25, 1.0)}
UPLINK_S, STICK_HZ = 0.150, 120
DEADBAND_DEG = 0.25  # data/aircraft/utility-uav.toml elevator_deadband_deg


def rows(db, sql, args=()):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        return con.execute(sql, args).fetchall()
    finally:
        con.close()


def pulses(kind, amp, width, start, t):
    edge, sign = start, 1.0
    if t < edge:
        return 0.0
    for w in ([1, 1] if kind == "doublet" else [3, 2, 1, 1]):
        edge += w * width
        if t < edge:
            return sign * amp
        sign = -sign
    return 0.0


db = os.path.join(tmp, "id.db")
p = subprocess.run([STATION, "--headless", "--session", os.path.join(EXAMPLES, "sessions", "identification.toml"),
                    "--db", db, "--json"], capture_output=True, text=True, timeout=300)
if p.returncode != 0:
    fail(f"reckon-station: exit {p.returncode}: {p.stderr.strip()[-400:]}")
    contract.finish("identification_point_contracts")
if not json.loads(p.stdout)["session"]["complete"]:
    fail("the identification session is not complete")

points = rows(db, "SELECT label, kind, planned_order FROM test_point ORDER BY planned_order")
if points != [("W1-RP1-id1", "identification", 1), ("W1-RP1-id2", "identification", 2), ("1211", "matrix", 3)]:
    fail(f"test points {points}")
passes = rows(db, "SELECT p.id, tp.label, p.status, r.pio FROM pass p JOIN test_point tp ON tp.id = p.test_point_id "
                  "LEFT JOIN rating r ON r.pass_id = p.id ORDER BY p.id")
if [(l, s) for _, l, s, _ in passes] != [("W1-RP1-id1", "complete"), ("W1-RP1-id2", "complete"), ("1211", "complete")]:
    fail(f"passes {passes}")
if [r is None for *_, r in passes] != [True, True, False]:
    fail(f"only the matrix point is rated: {passes}")
# A second run flies nothing: an unrated identification pass counts once complete.
again = subprocess.run([STATION, "--headless", "--session", os.path.join(EXAMPLES, "sessions", "identification.toml"),
                        "--db", db, "--json"], capture_output=True, text=True, timeout=300)
if again.returncode != 0 or json.loads(again.stdout)["session"]["passes_flown_now"] != 0:
    fail(f"a complete session flew again: {again.stdout[:300]} {again.stderr[-300:]}")

for pid, label, _, _ in passes[:2]:
    kind, amp, width, start = inputs[label]
    note = rows(db, "SELECT text FROM event WHERE pass_id = ? AND kind = 'identification_input'", (pid,))
    if len(note) != 1 or not note[0][0].startswith(kind + ":amplitude_deg=2"):
        fail(f"{label}: identification_input event {note}")
    exp = os.path.join(tmp, f"{label}.toml")
    with open(exp, "w") as f:
        f.write(f'aircraft = "utility-uav"\nduration_s = 8\n[rates]\nstick_hz = 120\ndisplay_hz = 30\n'
                f'[input]\nkind = "{kind}"\namplitude_deg = {amp}\npulse_s = {width}\nstart_s = {start}\n'
                f'[task]\nname = "mil1797a-1a"\n')
    out = os.path.join(tmp, f"{label}.csv")
    s = subprocess.run([RECKON, "simulate", exp, "--csv", out], capture_output=True, text=True, timeout=120)
    if s.returncode != 0:
        fail(f"reckon simulate {label}: {s.stderr.strip()}")
        continue
    with open(out) as f:
        sim = {round(float(r["t_s"]) * STICK_HZ): r for r in csv.DictReader(l for l in f if not l.startswith("#"))}
    samples = rows(db, "SELECT t_s, elevator_deg, theta_D_deg FROM sample WHERE pass_id = ? ORDER BY id", (pid,))
    if len(samples) < 8 * 30:
        fail(f"{label}: {len(samples)} samples")
    peak = max(abs(th) for _, _, th in samples)
    if peak < 0.5:
        fail(f"{label}: the input did not move the aircraft (peak theta_D {peak} deg)")
    delay = UPLINK_S + 1 / STICK_HZ
    edges = [start + delay + width * n for n in range(8)]
    bad_e, bad_th, moved = [], [], 0
    for t, e, th in samples:
        k = round(t * STICK_HZ)
        r = sim.get(k)
        if r is None or abs(k / STICK_HZ - t) > 1e-9:
            bad_th.append((t, "no simulate row"))
            continue
        if min(abs(t - x) for x in edges) > 1e-6 and abs(e - pulses(kind, amp - DEADBAND_DEG, width, start + delay, t)) > 1e-9:
            bad_e.append((t, e))
        moved += e != 0
        if abs(th - float(r["theta_D_deg"])) > 1e-9 * peak or abs(e - float(r["elevator_deg"])) > 1e-9 * amp:
            bad_th.append((t, th, r["theta_D_deg"], e, r["elevator_deg"]))
    if bad_e:
        fail(f"{label}: elevator_deg is not the input at {bad_e[:4]}")
    if bad_th:
        fail(f"{label}: the pass differs from reckon simulate at {bad_th[:4]}")
    if moved < 0.9 * (2 if kind == "doublet" else 7) * width * 30:
        fail(f"{label}: the elevator moved in only {moved} frames")

# Outside a session: --input flies one pass headless with no --pilot; its experiment has [input], no [pilot].
one = subprocess.run([STATION, "--headless", "--input", "doublet:amplitude_deg=2,pulse_s=0.3", "--duration", "4", "--json"],
                     capture_output=True, text=True, timeout=120)
if one.returncode != 0:
    fail(f"reckon-station --input: exit {one.returncode}: {one.stderr.strip()[-300:]}")
else:
    toml = json.loads(one.stdout).get("experiment_toml", "")
    if "[input]" not in toml or "[pilot]" in toml or 'kind = "doublet"' not in toml:
        fail(f"reckon-station --input: experiment {toml!r}")
for args, word in [(["--input", "doublet:amplitude_deg=2", "--pilot", "crossover"], "--pilot"),
                   (["--input", "doublet:amplitude_deg=0"], "amplitude_deg"),
                   (["--input", "doublet:amplitude_deg=2", "--session", os.path.join(EXAMPLES, "sessions", "quick.toml"),
                     "--db", os.path.join(tmp, "x.db")], "--input")]:
    bad = subprocess.run([STATION, "--headless", *args], capture_output=True, text=True, timeout=60)
    lines = [l for l in bad.stderr.strip().splitlines() if l]
    if bad.returncode != 2 or len(lines) != 1 or word not in lines[0]:
        fail(f"reckon-station {' '.join(args)}: exit {bad.returncode}, {lines}")

contract.finish("identification_point_contracts")
