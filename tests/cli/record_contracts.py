#!/usr/bin/env python3
"""Contract of `reckon record list|export|check` and `reckon stats ... --db`
(issue 13 item 6, issue 14 item 5) on a session written by SessionRecorder
(record_session_fixture), read back independently with Python's own sqlite3:
every listed value, exported cell and committed-row count is compared with
what sqlite3 reads from the file. A session left by a station killed with
SIGKILL (record_crash_child) passes `record check`. Bad input: one error line
naming the field and the value, exit 2, nothing on stdout.
Usage: record_contracts.py RECKON RECORD_SESSION_FIXTURE RECORD_CRASH_CHILD"""
import csv
import json
import os
import signal
import sqlite3
import statistics
import subprocess
import sys
import tempfile
import time

import contract
from contract import failures, fail, run, run_json, expect_error

contract.RECKON = sys.argv[1]
FIXTURE, CRASH_CHILD = sys.argv[2], sys.argv[3]


def check(cond, what):
    if not cond:
        fail(what)


def expect_input_error(args, *must_contain):
    """expect_error, and the exit status of invalid input (2)."""
    expect_error(args, *must_contain)
    p = run(*args, expect_ok=False)
    check(p.returncode == 2, f"{' '.join(args)}: exit {p.returncode}, expected 2")


def rows(db, sql, *params):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        return con.execute(sql, params).fetchall()
    finally:
        con.close()


tmp = tempfile.mkdtemp(prefix="reckon-record-cli-")
db = os.path.join(tmp, "s.db")
p = subprocess.run([FIXTURE, db], capture_output=True, text=True)
if p.returncode != 0:
    print(f"record_session_fixture failed: {p.stderr}")
    sys.exit(1)

PASSES_SQL = ("SELECT p.id, tp.number, pl.number, p.status, p.planned_delay_s, p.achieved_delay_s, p.rmste_deg, "
              "p.rmsde_deg, p.percent_desired, p.percent_adequate, p.void_reason, p.start_unix_s, p.end_unix_s "
              "FROM pass p JOIN test_point tp ON tp.id = p.test_point_id JOIN pilot pl ON pl.id = p.pilot_id "
              "ORDER BY p.id")
passes = rows(db, PASSES_SQL)
ratings = {r[0]: r[1:] for r in rows(db, "SELECT pass_id, cooper_harper, pio, comment, rated_unix_s FROM rating")}
check(len(passes) == 7, f"fixture: 7 passes, sqlite3 reads {len(passes)}")

# ---- record list --------------------------------------------------------------
d = run_json("record", "list", "--db", db)
s = d.get("sessions", [{}])[0]
(seed, label, settings, started), = rows(db, "SELECT seed, label, settings_json, started_unix_s FROM session")
check(s.get("seed") == seed and s.get("label") == label and s.get("started_unix_s") == started
      and s.get("settings") == json.loads(settings), f"list session: {s}")
check([(p["number"], p["experience_hours"], p["role"]) for p in d.get("pilots", [])]
      == rows(db, "SELECT number, experience_hours, role FROM pilot ORDER BY number"), f"list pilots: {d.get('pilots')}")
check([(p["number"], p["added_delay_s"], p["compensation"], p["task"], p["planned_order"], p["kind"])
       for p in d.get("test_points", [])]
      == rows(db, "SELECT number, added_delay_s, compensation, task, planned_order, kind FROM test_point ORDER BY number"),
      f"list test points: {d.get('test_points')}")
listed = d.get("passes", [])
check(len(listed) == len(passes), f"list: {len(listed)} passes, sqlite3 {len(passes)}")
for lp, sp in zip(listed, passes):
    pid, point, rp, status, planned, achieved, rmste, rmsde, pdes, padq, void_reason, start, end = sp
    check((lp["id"], lp["test_point"], lp["pilot"], lp["status"], lp["planned_delay_s"], lp["void_reason"],
           lp["start_unix_s"], lp["end_unix_s"]) == (pid, point, rp, status, planned, void_reason, start, end),
          f"list pass {pid}: {lp}")
    m = lp["metrics"]
    if rmste is None:
        check(m is None, f"list pass {pid}: metrics {m}, sqlite3 NULL")
    else:
        check(m is not None and (m["achieved_delay_s"], m["rmste_deg"], m["rmsde_deg"], m["percent_desired"],
                                 m["percent_adequate"]) == (achieved, rmste, rmsde, pdes, padq),
              f"list pass {pid} metrics: {m}")
    r = lp["rating"]
    if pid in ratings:
        check(r is not None and (r["cooper_harper"], r["pio"], r["comment"], r["rated_unix_s"]) == ratings[pid],
              f"list pass {pid} rating: {r}")
    else:
        check(r is None, f"list pass {pid}: rating {r}, none in sqlite3")
statuses = [sp[3] for sp in passes]
c = d.get("counts", {})
check(c == {"passes": 7, "complete": statuses.count("complete"), "incomplete": statuses.count("incomplete"),
            "open": statuses.count("open"), "voided": statuses.count("voided"), "rated": len(ratings)}, f"counts {c}")
check(statuses.count("voided") == 1 and statuses.count("incomplete") == 1, f"fixture statuses {statuses}")
p = run("record", "list", "--db", db)
check("7 passes: 5 complete, 1 incomplete, 0 open, 1 voided; 5 rated" in p.stdout, f"list text: {p.stdout[-300:]!r}")

# ---- record export ------------------------------------------------------------
def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(cell):
    return None if cell == "" else float(cell)


out = os.path.join(tmp, "csv")
e = run_json("record", "export", "--db", db, "--format", "csv", "--out", out)
names = sorted(os.listdir(out)) if os.path.isdir(out) else []
want = sorted(["session.csv", "pilot.csv", "test_point.csv", "pass.csv", "event.csv", "rating.csv"]
              + [f"pass-{sp[0]}-{t}.csv" for sp in passes for t in ("sample", "telemetry")])
check(names == want, f"export csv files: {names}")
check(sorted(os.path.basename(f) for f in e.get("files", [])) == want and e.get("what") == "all", f"export --json {e}")
if "pass.csv" in names:
    got = read_csv(os.path.join(out, "pass.csv"))
    check(len(got) == len(passes), f"pass.csv rows {len(got)}")
    for g, sp in zip(got, passes):
        check((int(g["id"]), int(g["test_point"]), int(g["pilot"]), g["status"], float(g["planned_delay_s"]),
               num(g["achieved_delay_s"]), num(g["rmste_deg"]), num(g["rmsde_deg"]), num(g["percent_desired"]),
               num(g["percent_adequate"]), g["void_reason"]) == sp[:11], f"pass.csv row {g} vs {sp}")
if "rating.csv" in names:
    got = {int(g["pass_id"]): (int(g["cooper_harper"]), int(g["pio"]), g["comment"], float(g["rated_unix_s"]))
           for g in read_csv(os.path.join(out, "rating.csv"))}
    check(got == ratings, f"rating.csv {got}")
for sp in passes:
    name = f"pass-{sp[0]}-sample.csv"
    if name in names:
        got = read_csv(os.path.join(out, name))
        db_rows = rows(db, "SELECT t_s, theta_T_deg, stick FROM sample WHERE pass_id = ? ORDER BY id", sp[0])
        check([(float(g["t_s"]), float(g["theta_T_deg"]), float(g["stick"])) for g in got] == db_rows,
              f"{name}: {len(got)} rows vs {len(db_rows)}")

# One file with --what; json read back.
jf = os.path.join(tmp, "ratings.json")
run("record", "export", "--db", db, "--format", "json", "--what", "ratings", "--out", jf)
try:
    with open(jf) as f:
        cols = json.load(f)["tables"]["rating"]["columns"]
    check(list(zip(cols["pass_id"], cols["cooper_harper"], cols["pio"]))
          == [(k, v[0], v[1]) for k, v in sorted(ratings.items())], f"ratings.json {cols}")
except (OSError, KeyError, json.JSONDecodeError) as x:
    fail(f"ratings.json: {x}")

# Every --what as .mat files in a folder (Octave's load is tested by record_export_test).
md = os.path.join(tmp, "mat")
run("record", "export", "--db", db, "--format", "mat", "--out", md)
for w in ("passes", "ratings", "samples"):
    path = os.path.join(md, f"{w}.mat")
    try:
        with open(path, "rb") as f:
            check(f.read(19) == b"MATLAB 5.0 MAT-file", f"{path}: not a MATLAB 5 file")
    except OSError as x:
        fail(f"export mat: {x}")

# --pass: only that pass's rows.
incomplete = [sp[0] for sp in passes if sp[3] == "incomplete"][0]
od = os.path.join(tmp, "one")
run("record", "export", "--db", db, "--format", "csv", "--what", "samples", "--pass", str(incomplete), "--out", od)
names = sorted(os.listdir(od)) if os.path.isdir(od) else []
check(names == [f"pass-{incomplete}-sample.csv", f"pass-{incomplete}-telemetry.csv"], f"--pass files {names}")
if names:
    n = len(read_csv(os.path.join(od, names[0])))
    (count,), = rows(db, "SELECT count(*) FROM sample WHERE pass_id = ?", incomplete)
    check(n == count and n > 0, f"--pass {incomplete}: {n} frames, sqlite3 {count}")
pj = os.path.join(tmp, "pass.json")
run("record", "export", "--db", db, "--format", "json", "--what", "passes", "--pass", str(incomplete), "--out", pj)
try:
    with open(pj) as f:
        t = json.load(f)["tables"]
    check(t["pass"]["columns"]["id"] == [incomplete] and len(t["pilot"]["columns"]["number"]) == 2,
          f"--pass passes.json: {t['pass']['columns']['id']}")
except (OSError, KeyError, json.JSONDecodeError) as x:
    fail(f"--pass json: {x}")

# ---- record check -------------------------------------------------------------
k = run_json("record", "check", "--db", db)
check(k.get("ok") is True and k.get("integrity_check") == ["ok"], f"check: {k.get('integrity_check')}")
for kp, sp in zip(k.get("passes", []), passes):
    (ns, last_t), = rows(db, "SELECT count(*), max(t_s) FROM sample WHERE pass_id = ?", sp[0])
    (nt,), = rows(db, "SELECT count(*) FROM telemetry WHERE pass_id = ?", sp[0])
    check((kp["id"], kp["status"], kp["samples"], kp["telemetry"], kp["last_sample_t_s"]) == (sp[0], sp[3], ns, nt, last_t),
          f"check pass {sp[0]}: {kp}")
(ns,), = rows(db, "SELECT count(*) FROM sample")
check(k.get("samples") == ns and len(k.get("passes", [])) == 7, f"check totals {k.get('samples')} vs {ns}")

# A station killed with SIGKILL mid-pass: the file checks out, the pass is
# open with exactly the frames committed before the kill.
crash = os.path.join(tmp, "crash.db")
child = subprocess.Popen([CRASH_CHILD, crash], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
time.sleep(1.5)
child.send_signal(signal.SIGKILL)
child.wait()
k = run_json("record", "check", "--db", crash)
(ns, nt), = rows(crash, "SELECT (SELECT count(*) FROM sample), (SELECT count(*) FROM telemetry)")
kp = k.get("passes", [{}])
check(k.get("ok") is True and len(kp) == 1 and kp[0].get("status") == "open" and kp[0].get("samples") == ns > 0
      and kp[0].get("telemetry") == nt, f"check after kill -9: {k} (sqlite3: {ns} samples, {nt} arrivals)")
p = run("record", "check", "--db", crash)
check("integrity_check: ok" in p.stdout and f"committed: {ns} samples" in p.stdout, f"check text: {p.stdout!r}")

# ---- stats --db ---------------------------------------------------------------
# The view's rows (sqlite3) against what the statistics saw.
view = rows(db, 'SELECT tau_d_ms, chr FROM pass_summary')
s = run_json("stats", "describe", "--db", db, "--value", "chr", "--by", "tau_d_ms")
check(s.get("excluded_passes") == {"voided": 1, "incomplete": 1, "open": 0} and s.get("unrated_passes") == 1,
      f"excluded_passes: {s.get('excluded_passes')}, unrated_passes {s.get('unrated_passes')}")
for r in s.get("rows", []):
    vals = [c for t, c in view if t == r["key"]["tau_d_ms"]]
    check(r["n"] == len(vals) and contract.close(r["mean"], statistics.mean(vals), 1e-12)
          and contract.close(r["std"], statistics.stdev(vals), 1e-12), f"describe --db {r} vs {vals}")
check(sum(r["n"] for r in s.get("rows", [])) == len(view) == 4, f"describe --db: {len(view)} rated complete passes")
p = run("stats", "describe", "--db", db, "--value", "rmste_deg", "--by", "rp")
check("passes left out: 1 voided, 1 incomplete, 0 open; 1 unrated pass(es) in, without ratings" in p.stdout,
      f"describe --db text: {p.stdout!r}")
# RMSTE counts the unrated complete pass too (sqlite3: every complete pass).
s = run_json("stats", "describe", "--db", db, "--value", "rmste_deg")
done = rows(db, "SELECT rmste_deg FROM pass WHERE status = 'complete'")
check(s.get("rows") and s["rows"][0]["n"] == len(done) == 5
      and contract.close(s["rows"][0]["mean"], statistics.mean(v for v, in done), 1e-12),
      f"describe --db rmste_deg: {s.get('rows')} vs the complete passes {done}")

# ---- bad input ------------------------------------------------------------------
missing = os.path.join(tmp, "no-such.db")
text = contract.write_file(tmp, "notes.txt", "not a database\n")
other = os.path.join(tmp, "other.db")
con = sqlite3.connect(other)
con.execute("CREATE TABLE t (x)")
con.commit()
con.close()
for cmd in (["record", "list"], ["record", "check"], ["record", "export", "--format", "csv", "--out", os.path.join(tmp, "x")],
            ["stats", "describe", "--value", "chr"]):
    expect_input_error([*cmd, "--db", missing], "db = " + missing)
    expect_input_error([*cmd, "--db", text], "db = " + text, "not a reckon session database")
    expect_input_error([*cmd, "--db", other], "db = " + other, "not a reckon session database")
exp = ["record", "export", "--db", db]
expect_input_error([*exp, "--format", "xls", "--out", os.path.join(tmp, "y")], "format = 'xls'", "csv, mat or json")
expect_input_error([*exp, "--format", "csv", "--what", "frames", "--out", os.path.join(tmp, "y")], "what = 'frames'")
expect_input_error([*exp, "--format", "csv", "--out", "/nonexistent-reckon/a/b"], "out = /nonexistent-reckon/a/b",
                   "does not exist")
expect_input_error([*exp, "--format", "mat", "--what", "passes", "--out", "/nonexistent-reckon/s.mat"],
                   "out = /nonexistent-reckon/s.mat")
expect_input_error([*exp, "--format", "json", "--out", text], "out = " + text, "is a file")
expect_input_error([*exp, "--format", "csv", "--pass", "99", "--out", os.path.join(tmp, "z")], "pass = 99",
                   "no such pass")
expect_input_error([*exp, "--format", "csv", "--pass", "two", "--out", os.path.join(tmp, "z")], "pass = 'two'")
check(not os.path.exists(os.path.join(tmp, "y")) and not os.path.exists(os.path.join(tmp, "z")),
      "a refused export wrote nothing")
expect_input_error(["stats", "describe", "--value", "chr"], "data = ''", "--db")
expect_error(["stats", "describe", "--db", db, "--table", "pass", "--value", "chr"], "--db", "--table")

contract.finish("record_contracts")
