"""reckon-station --session end to end (issue 14): a session file flown
headless with model pilots into its database, killed with kill -9 and
resumed (the statistics equal an uninterrupted run's), exported to CSV and
MAT (read back by GNU Octave), analysed by `reckon stats --db`; bad session
files are refused naming the field.

Usage: session_contracts.py RECKON_STATION RECKON EXAMPLES_DIR
"""
import csv
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
import contract  # noqa: E402
from contract import fail, close  # noqa: E402

STATION, RECKON, EXAMPLES = sys.argv[1:4]
tmp = tempfile.mkdtemp(prefix="session-contracts-")


def station(*args, timeout=600):
    return subprocess.run([STATION, *args], capture_output=True, text=True, timeout=timeout)


def station_json(*args, timeout=600):
    p = station(*args, "--json", timeout=timeout)
    if p.returncode != 0:
        fail(f"reckon-station {' '.join(args)}: exit {p.returncode}: {p.stderr.strip()[-400:]}")
        return {}
    return json.loads(p.stdout)


def rows(db, sql, args=()):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        return con.execute(sql, args).fetchall()
    finally:
        con.close()


def session_file(name, text):
    return contract.write_file(tmp, name, text)


# The statistics a session yields, in a form independent of pass ids and of
# how often a pass was interrupted: every rated complete pass by pilot and point.
def outcome(db):
    return rows(db, "SELECT rp, point, kind, tau_d_ms, round(rmste_deg, 12), round(rmsde_deg, 12), chr, pior, comment "
                    "FROM pass_summary ORDER BY rp, point")


# 1. quick.toml: two points, compensation off and on, well under a minute.
quick_db = os.path.join(tmp, "quick.db")
t0 = time.monotonic()
q = station_json("--headless", "--session", os.path.join(EXAMPLES, "quick.toml"), "--db", quick_db)
quick_s = time.monotonic() - t0
if quick_s > 45:
    fail(f"quick.toml took {quick_s:.1f} s (should be well under a minute)")
if q:
    if not q["session"]["complete"]:
        fail(f"quick session not complete: {q['session']}")
got = rows(quick_db, "SELECT tp.label, tp.compensation, p.status, r.cooper_harper, r.pio FROM pass p "
                     "JOIN test_point tp ON tp.id = p.test_point_id JOIN rating r ON r.pass_id = p.id ORDER BY p.id")
if [g[0] for g in got] != ["1211", "2211"] or [g[2] for g in got] != ["complete", "complete"]:
    fail(f"quick session passes: {got}")
elif got[0][1] != "none" or not got[1][1].startswith("kalman"):
    fail(f"quick session compensation: {got}")
for g in got:
    if not (1 <= g[3] <= 10 and 1 <= g[4] <= 6):
        fail(f"quick session rating out of scale: {g}")
# A second run of a complete session flies nothing and changes nothing.
before = outcome(quick_db)
again = station_json("--headless", "--session", os.path.join(EXAMPLES, "quick.toml"), "--db", quick_db)
if again and again["session"]["passes_flown_now"] != 0:
    fail(f"a complete session was flown again: {again['session']}")
if outcome(quick_db) != before:
    fail("re-running a complete session changed its database")

# 2. Objective 1 for six pilots, uninterrupted (the reference).
obj1 = os.path.join(EXAMPLES, "objective1.toml")
ref_db = os.path.join(tmp, "ref.db")
ref = station_json("--headless", "--session", obj1, "--db", ref_db)
ref_rows = outcome(ref_db)
n_points = rows(ref_db, "SELECT count(*) FROM test_point")[0][0]
if len(ref_rows) < 6 * 8:
    fail(f"objective 1: only {len(ref_rows)} rated passes")
# Every pilot's matrix: Table D.2's six delays, numbered 1 2 Y Z, Z = 1..6.
for rp in range(1, 7):
    m = rows(ref_db, "SELECT number, added_delay_s FROM test_point WHERE kind = 'matrix' AND pilot_number = ? "
                     "ORDER BY planned_order", (rp,))
    if [n for n, _ in m] != [1200 + rp * 10 + z for z in range(1, 7)]:
        fail(f"RP{rp} matrix numbers in planned order: {m}")
    if sorted(round(d * 1000, 2) for _, d in m) != [33.33, 66.67, 100.0, 133.33, 166.67, 200.0]:
        fail(f"RP{rp} matrix delays: {m}")
    first = rows(ref_db, "SELECT kind FROM test_point WHERE pilot_number = ? ORDER BY planned_order LIMIT 2", (rp,))
    if [k for (k,) in first] != ["warmup", "worst_case"]:
        fail(f"RP{rp} does not start with the warm-up and the worst case: {first}")
# The build-up: each pilot's tau_d,max is the delay of its first PIOR >= 5, or none within 400 ms.
if ref:
    for b in ref["session"]["build_up"]:
        for p in b["pilots"]:
            piors = p["pior_by_step"]
            first5 = next((i for i, v in enumerate(piors) if v >= 5), None)
            want = None if first5 is None else p["delay_ms_by_step"][first5]
            same = (want is None and p["tau_d_max_ms"] is None) or (
                want is not None and p["tau_d_max_ms"] is not None and close(p["tau_d_max_ms"], want, 1e-12))
            if not same or (first5 is not None and first5 != len(piors) - 1):
                fail(f"build-up RP{p['rp']}: {p}")

# 3. Killed with kill -9 at several moments, each time resumed: the same outcome.
kill_db = os.path.join(tmp, "killed.db")
kills = 0
for delay_s in (0.6, 1.2, 2.0, 3.0):
    proc = subprocess.Popen([STATION, "--headless", "--session", obj1, "--db", kill_db],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(delay_s)
    if proc.poll() is None:
        proc.send_signal(signal.SIGKILL)
        kills += 1
    proc.wait()
    if rows(kill_db, "PRAGMA integrity_check")[0][0] != "ok":
        fail(f"integrity_check after kill at {delay_s} s")
resumed = station_json("--headless", "--session", obj1, "--db", kill_db)
if kills < 2:
    fail(f"only {kills} kills landed before the session finished (machine too fast for the test?)")
if resumed and not resumed["session"]["complete"]:
    fail("the resumed session is not complete")
if outcome(kill_db) != ref_rows:
    a, b = outcome(kill_db), ref_rows
    diff = [x for x in a if x not in b][:3] + ["|"] + [x for x in b if x not in a][:3]
    fail(f"killed-and-resumed session differs from the uninterrupted one: {diff}")
if rows(kill_db, "SELECT count(*) FROM test_point")[0][0] != n_points:
    fail("killed-and-resumed session has a different number of test points")
for tool in (["describe", "--value", "chr", "--groups", "role"], ["describe", "--value", "rmste_deg", "--by", "tau_d_ms"]):
    a = subprocess.run([RECKON, "stats", *tool, "--db", ref_db, "--json"], capture_output=True, text=True)
    b = subprocess.run([RECKON, "stats", *tool, "--db", kill_db, "--json"], capture_output=True, text=True)
    if a.returncode != 0 or b.returncode != 0:
        fail(f"stats {' '.join(tool)} --db: exit {a.returncode}/{b.returncode}: {a.stderr.strip()} {b.stderr.strip()}")
        continue
    ja, jb = json.loads(a.stdout), json.loads(b.stdout)
    ja.pop("source", None), jb.pop("source", None)
    ja.pop("db", None), jb.pop("db", None)
    # The interrupted passes are excluded from the analysis (and counted as such).
    if sum(jb.get("excluded_passes", {}).values()) == 0:
        fail(f"stats {' '.join(tool)}: the killed session lists no excluded (interrupted) pass")
    for k in set(ja) | set(jb):
        if k not in ("source", "db", "data", "excluded_passes") and ja.get(k) != jb.get(k):
            fail(f"stats {' '.join(tool)}: key {k} differs: {str(ja.get(k))[:200]} vs {str(jb.get(k))[:200]}")

# 4. A kill during a real-time pass: the pass is marked incomplete and flown again.
rt = session_file("rt.toml", open(os.path.join(EXAMPLES, "quick.toml")).read().replace(
    'aircraft = "utility-uav"', 'aircraft = "utility-uav"\nduration_s = 3'))
rt_db = os.path.join(tmp, "rt.db")
proc = subprocess.Popen([STATION, "--headless", "--realtime", "--session", rt, "--db", rt_db],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(4.5)  # the first pass (3 s) is done and rated, the second is in flight
proc.send_signal(signal.SIGKILL)
proc.wait()
mid = rows(rt_db, "SELECT tp.label, p.status FROM pass p JOIN test_point tp ON tp.id = p.test_point_id ORDER BY p.id")
if mid[:1] != [("1211", "complete")] or len(mid) != 2 or mid[1][1] != "open":
    fail(f"real-time session killed in its second pass: {mid}")
station_json("--headless", "--session", rt, "--db", rt_db)
after = rows(rt_db, "SELECT tp.label, p.status FROM pass p JOIN test_point tp ON tp.id = p.test_point_id ORDER BY p.id")
if after != [("1211", "complete"), ("2211", "incomplete"), ("2211", "complete")]:
    fail(f"after the resume: {after}")
rt_ref_db = os.path.join(tmp, "rt-ref.db")
station_json("--headless", "--session", rt, "--db", rt_ref_db)
if outcome(rt_db) != outcome(rt_ref_db):
    fail("real-time kill and resume differs from the uninterrupted run")

# 5. Export: CSV and MAT of the ratings and passes; Octave loads the MAT with the same numbers.
csv_dir = os.path.join(tmp, "csv")
subprocess.run([RECKON, "record", "export", "--db", ref_db, "--format", "csv", "--what", "ratings", "--out", csv_dir],
               capture_output=True, text=True)
mat = os.path.join(tmp, "ratings.mat")
e = subprocess.run([RECKON, "record", "export", "--db", ref_db, "--format", "mat", "--what", "ratings", "--out", mat],
                   capture_output=True, text=True)
if e.returncode != 0:
    fail(f"export mat: {e.stderr.strip()}")
with open(os.path.join(csv_dir, "rating.csv")) as f:
    csv_ratings = [(int(r["pass_id"]), int(r["cooper_harper"]), int(r["pio"])) for r in csv.DictReader(f)]
if len(csv_ratings) != len(ref_rows):
    fail(f"rating.csv holds {len(csv_ratings)} rows, the database {len(ref_rows)} rated passes")
octave = shutil.which("octave-cli") or shutil.which("octave")
if octave:
    script = (f"s = load('{mat}'); r = s.rating; "
              "printf('%d %d %d\\n', [double(r.pass_id(:))'; double(r.cooper_harper(:))'; double(r.pio(:))']);")
    o = subprocess.run([octave, "--no-gui", "-q", "--eval", script], capture_output=True, text=True, timeout=120)
    got = [tuple(int(x) for x in l.split()) for l in o.stdout.strip().splitlines() if l.strip()]
    if got != csv_ratings:
        fail(f"Octave's load of ratings.mat differs from rating.csv: {got[:3]} vs {csv_ratings[:3]} ({o.stderr.strip()[:200]})")
else:
    fail("octave-cli not found (scripts/setup.sh installs it)")
lst = subprocess.run([RECKON, "record", "list", "--db", ref_db, "--json"], capture_output=True, text=True)
if lst.returncode == 0:
    d = json.loads(lst.stdout)
    if len(d["pilots"]) != 6 or len(d["test_points"]) != n_points:
        fail(f"record list: {len(d['pilots'])} pilots, {len(d['test_points'])} points")
    if not any(p["label"].startswith("W1-RP") for p in d["test_points"]):
        fail("record list shows no unnumbered (warm-up, reset) point labels")
else:
    fail(f"record list: {lst.stderr.strip()}")

# 6. A different session file on the same database is refused; bad files name the field.
other = session_file("other.toml", open(os.path.join(EXAMPLES, "quick.toml")).read().replace("seed = 1", "seed = 2"))
contract.RECKON = STATION
contract.expect_error(["--headless", "--session", other, "--db", quick_db], "--session", "differs from the session")
base = open(os.path.join(EXAMPLES, "quick.toml")).read()
bad = {
    "task": (base.replace('task = "1A"', 'task = "3C"', 1), "objective[1].task = 3C"),
    "delay": (base.replace("delays_ms = [200]", "delays_ms = [-33]", 1), "objective[1].matrix[1].delays_ms = -33"),
    "duplicate": (base.replace("delays_ms = [200]", "delays_ms = [200, 200]", 1), "objective[1].matrix[1].point[2]"),
    "no pilots": (base[:base.index("[[pilot]]")] + base[base.index("[[objective]]"):], "pilot = (none)"),
    "unknown key": (base.replace("seed = 1", "seed = 1\nsed = 2"), "session.sed"),
    "compensator": (base.replace('"kalman:measure=theta"', '"kalman:measure=beta"'), "objective[2].compensator"),
}
for name, (text, needle) in bad.items():
    f = session_file(f"bad-{name.replace(' ', '-')}.toml", text)
    contract.expect_error(["--headless", "--session", f, "--db", os.path.join(tmp, f"bad-{len(name)}.db")], needle)
contract.expect_error(["--headless", "--session", os.path.join(EXAMPLES, "quick.toml")], "--db")
contract.expect_error(["--headless", "--session", os.path.join(EXAMPLES, "quick.toml"), "--db", quick_db, "--delay", "0.1"],
                      "--delay")
contract.expect_error(["--headless", "--session", os.path.join(EXAMPLES, "quick.toml"), "--db", quick_db, "--rp", "7"],
                      "--rp = 7")

print(f"quick.toml: {quick_s:.1f} s; objective 1: {len(ref_rows)} rated passes, {n_points} points; {kills} kills")
contract.finish("session_contracts")
