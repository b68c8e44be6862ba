"""The rating dialog at the station's windows (issue 14 item 3), end to end:
reckon-station with a real pilot's window and conductor's panel under X
(Xvfb in CI), a short pass, then the answers typed as real X key events
(xdotool, XTEST) into the pilot's window and the verdict into the
conductor's panel; the session database says what was stored.

  1. CHR 4 / PIOR 2 with a comment, accepted: one rating row.
  2. Void and re-fly: the first pass voided with the conductor's reason, the
     same pass flown again and rated.
  3. The conductor's Q: the session ends after the pass, unrated.
  4. SIGTERM during the dialog: the station ends at once (no hang), and its
     --screenshot is the pilot's card mid-dialog; two runs of different
     configurations (added delay, compensator) give the same pixels, so the
     pilot's window shows nothing of the configuration.
  5. --no-rating: no dialog.

Usage: rating_contracts.py RECKON_STATION. Exit 77 (skipped) without an X
display or xdotool, unless RECKON_REQUIRE_DISPLAY=1.
"""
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
from contract import fail  # noqa: E402
from png_rgb import png_rgb  # noqa: E402

STATION = sys.argv[1]
if not os.environ.get("DISPLAY") or not shutil.which("xdotool"):
    why = "no DISPLAY" if not os.environ.get("DISPLAY") else "no xdotool (scripts/setup.sh installs it)"
    if os.environ.get("RECKON_REQUIRE_DISPLAY") == "1":
        print(f"rating_contracts: RECKON_REQUIRE_DISPLAY=1 but {why}")
        sys.exit(1)
    print(f"rating_contracts: skipped: {why}")
    sys.exit(77)

tmp = tempfile.mkdtemp(prefix="rating-contracts-")
PILOT_WINDOW, PANEL = "^reckon station$", "^reckon conductor$"


def start(db, *extra):
    args = [STATION, "--pilot", "crossover", "--duration", "1", "--db", db, "--json", *extra]
    return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def db_rows(path, sql, args=()):
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=10)
    try:
        return con.execute(sql, args).fetchall()
    finally:
        con.close()


def window(name, timeout=20):
    end = time.time() + timeout
    while time.time() < end:
        p = subprocess.run(["xdotool", "search", "--name", name], capture_output=True, text=True)
        ids = p.stdout.split()
        if ids:
            return ids[-1]
        time.sleep(0.1)
    raise TimeoutError(f"no window named {name}")


def await_dialog(proc, db, ended_passes, timeout=30):
    """Waits until `ended_passes` passes have ended in the database (the
    station then asks for the rating), and a little more for the dialog."""
    end = time.time() + timeout
    while time.time() < end:
        if proc.poll() is not None:
            raise RuntimeError(f"the station exited ({proc.returncode}) before the dialog: {proc.stderr.read()}")
        try:
            n = db_rows(db, "SELECT COUNT(*) FROM pass WHERE status != 'open'")[0][0]
        except sqlite3.Error:
            n = 0
        if n >= ended_passes:
            time.sleep(0.5)
            return
        time.sleep(0.1)
    raise TimeoutError(f"pass {ended_passes} did not end within {timeout} s")


def keys(name, *keysyms):
    """Real key presses (XTEST) into the window named `name`, focused first."""
    w = window(name)
    subprocess.run(["xdotool", "windowfocus", "--sync", w], check=True, timeout=10)
    time.sleep(0.1)
    subprocess.run(["xdotool", "key", "--delay", "120", *keysyms], check=True, timeout=30)


def type_text(name, text):
    w = window(name)
    subprocess.run(["xdotool", "windowfocus", "--sync", w], check=True, timeout=10)
    time.sleep(0.1)
    subprocess.run(["xdotool", "type", "--delay", "60", text], check=True, timeout=30)


def finish(proc, label, timeout=60):
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        fail(f"{label}: the station did not end within {timeout} s after the verdict")
        return {}
    if proc.returncode != 0:
        fail(f"{label}: exit {proc.returncode}: {err.strip()}")
        return {}
    try:
        return json.loads(out)
    except json.JSONDecodeError as e:
        fail(f"{label}: stdout is not one JSON document ({e}): {out[:200]!r}")
        return {}


def pilot_rates(*answers, comment=None):
    keys(PILOT_WINDOW, *answers)
    if comment:
        type_text(PILOT_WINDOW, comment)
    keys(PILOT_WINDOW, "Return")


def run_case(label, fn):
    try:
        fn()
    except Exception as e:  # a timeout or a station that exited: this case fails, the others run
        fail(f"{label}: {e}")


# ---- 1. CHR 4 / PIOR 2 with a comment, accepted ------------------------------
def case_rated():
    db, shot = os.path.join(tmp, "rated.db"), os.path.join(tmp, "rated.png")
    p = start(db, "--screenshot", shot)
    await_dialog(p, db, 1)
    # Controllable, adequate, not satisfactory -> 4-6: 4. PIO: no divergence
    # entering the loop, no oscillations, undesirable motions, task not
    # compromised -> 2. A '5' out of the branch and a Ctrl+y are refused.
    pilot_rates("y", "y", "n", "8", "4", "ctrl+y", "n", "n", "y", "n", comment="slight bobble at the step")
    keys(PANEL, "Return")
    got = finish(p, "rated")
    ratings = db_rows(db, "SELECT pass_id, cooper_harper, pio, comment FROM rating")
    passes = db_rows(db, "SELECT id, status FROM pass")
    if len(passes) != 1 or passes[0][1] != "complete":
        fail(f"rated: passes {passes}, expected one complete pass")
    if len(ratings) != 1 or ratings[0][1:] != (4, 2, "slight bobble at the step") or ratings[0][0] != passes[0][0]:
        fail(f"rated: rating rows {ratings}, expected (pass {passes[0][0] if passes else '?'}, 4, 2, "
             f"'slight bobble at the step')")
    if got and got["passes"] != 1:
        fail(f"rated: {got['passes']} passes flown, expected 1")


# ---- 2. void and re-fly --------------------------------------------------------
def case_void():
    db = os.path.join(tmp, "void.db")
    p = start(db)
    await_dialog(p, db, 1)
    pilot_rates("y", "y", "y", "2", "n", "n", "n")
    keys(PANEL, "v")
    type_text(PANEL, "stick slipped")
    keys(PANEL, "Return")
    await_dialog(p, db, 2)  # the same pass flown again, then rated
    pilot_rates("y", "n", "7", "n", "y", "n", comment="pio at the big step")
    keys(PANEL, "Return")
    got = finish(p, "void")
    passes = db_rows(db, "SELECT id, status, void_reason FROM pass ORDER BY id")
    ratings = db_rows(db, "SELECT pass_id, cooper_harper, pio, comment FROM rating")
    if [x[1] for x in passes] != ["voided", "complete"]:
        fail(f"void: passes {passes}, expected one voided then one complete")
    elif passes[0][2] != "voided by the conductor: stick slipped":
        fail(f"void: reason {passes[0][2]!r}, expected 'voided by the conductor: stick slipped'")
    # CHR 7 (adequate performance not attainable), PIOR 4 (oscillations, not divergent).
    if len(passes) == 2 and ratings != [(passes[1][0], 7, 4, "pio at the big step")]:
        fail(f"void: ratings {ratings}, expected only the re-flown pass {passes[1][0]} rated 7 / 4")
    if got and got["passes"] != 2:
        fail(f"void: {got['passes']} flights, expected 2 (the voided pass and its re-fly)")
    # The same pass again: the same seed, so the pilot model flies the same pass.
    if got and len(got["per_pass"]) == 2 and got["per_pass"][0]["rmste_deg"] != got["per_pass"][1]["rmste_deg"]:
        fail(f"void: the re-fly's RMSTE {got['per_pass'][1]['rmste_deg']} != the voided pass's "
             f"{got['per_pass'][0]['rmste_deg']} (same pass, same seed, same pilot model)")


# ---- 3. the conductor ends the session ----------------------------------------
def case_quit():
    db = os.path.join(tmp, "quit.db")
    p = start(db, "--passes", "3")
    await_dialog(p, db, 1)
    pilot_rates("y", "y", "y", "1", "n", "n", "n")
    keys(PANEL, "q")
    got = finish(p, "quit")
    passes = db_rows(db, "SELECT status FROM pass")
    if passes != [("complete",)]:
        fail(f"quit: passes {passes}, expected one complete pass of the 3 asked")
    if db_rows(db, "SELECT COUNT(*) FROM rating")[0][0] != 0:
        fail("quit: a rating was stored for the pass the conductor ended on")
    if not db_rows(db, "SELECT 1 FROM event WHERE kind = 'end_session'"):
        fail("quit: no end_session event")
    if got and got["passes"] != 1:
        fail(f"quit: {got['passes']} passes flown, expected 1")


# ---- 4. SIGTERM mid-dialog; the pilot's card is blind to the configuration ----
def card_mid_dialog(name, *config):
    db, shot = os.path.join(tmp, f"{name}.db"), os.path.join(tmp, f"{name}.png")
    p = start(db, "--screenshot", shot, *config)
    await_dialog(p, db, 1)
    keys(PILOT_WINDOW, "y", "y", "n", "5", "n", "y")  # at "are the oscillations divergent?"
    time.sleep(0.5)
    t0 = time.time()
    p.send_signal(signal.SIGTERM)
    finish(p, f"SIGTERM {name}", timeout=15)
    if time.time() - t0 > 10:
        fail(f"SIGTERM {name}: {time.time() - t0:.1f} s to end during the dialog")
    return png_rgb(shot) if os.path.exists(shot) else None


def case_blind():
    a = card_mid_dialog("blind-a", "--delay", "0.1")
    b = card_mid_dialog("blind-b", "--delay", "0.3", "--compensator", "kalman")
    if not a or not b:
        fail("blind: no screenshot of the pilot's window")
        return
    w, h, rows = a
    question = sum(1 for line in rows for x in range(w) if tuple(line[3 * x:3 * x + 3]) == (255, 230, 120))
    background = sum(1 for line in rows for x in range(w) if tuple(line[3 * x:3 * x + 3]) == (16, 18, 24))
    # The card: its dark background, and the question in its colour (text
    # of a 1.25 em line: hundreds of pixels), not the HUD.
    if background < 0.8 * w * h:
        fail(f"blind: {background} of {w * h} pixels are the card's background: not the rating card")
    if question < 200:
        fail(f"blind: {question} pixels of the question's colour: no question on the card")
    if (w, h, rows) != b:
        diff = sum(1 for ra, rb in zip(rows, b[2]) for i in range(0, len(ra), 3) if ra[i:i + 3] != rb[i:i + 3])
        fail(f"blind: the pilot's card differs by {diff} pixels between +0.1 s/no compensation and "
             f"+0.3 s/kalman: the pilot's window shows something of the configuration")


# ---- 5. --no-rating -------------------------------------------------------------
def case_no_rating():
    db = os.path.join(tmp, "norating.db")
    got = finish(start(db, "--no-rating"), "--no-rating", timeout=60)
    if db_rows(db, "SELECT status FROM pass") != [("complete",)]:
        fail(f"--no-rating: passes {db_rows(db, 'SELECT status FROM pass')}")
    if got and got["passes"] != 1:
        fail(f"--no-rating: {got['passes']} passes")


# ---- 6. a session file flown by a person at the window ---------------------------
# Issue 14: the points come from the session, the pilot rates each at the
# dialog, the conductor's Q ends the session; a resume (headless, the model
# pilot) voids the unrated pass and flies it again.
SESSION = """
[session]
label = "two points at the window"
seed = 4
duration_s = 1
[[pilot]]
number = 3
experience_hours = 4500
[[objective]]
number = 1
compensator = "none"
  [[objective.matrix]]
  mop = 2
  delays_ms = [100]
[[objective]]
number = 2
compensator = "kalman:measure=theta"
  [[objective.matrix]]
  mop = 2
  delays_ms = [100]
"""


def case_session():
    db = os.path.join(tmp, "session.db")
    session = contract.write_file(tmp, "window-session.toml", SESSION)
    p = subprocess.Popen([STATION, "--session", session, "--db", db, "--json"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    await_dialog(p, db, 1)
    pilot_rates("y", "y", "y", "3", "n", "n", "n", comment="first point")
    keys(PANEL, "Return")
    await_dialog(p, db, 2)
    pilot_rates("y", "y", "n", "5", "n", "n", "y", "y")
    keys(PANEL, "q")
    got = finish(p, "session")
    passes = db_rows(db, "SELECT tp.label, p.status FROM pass p JOIN test_point tp ON tp.id = p.test_point_id ORDER BY p.id")
    ratings = db_rows(db, "SELECT cooper_harper, pio, comment FROM rating ORDER BY pass_id")
    if passes != [("1231", "complete"), ("2231", "complete")] or ratings != [(3, 1, "first point")]:
        fail(f"session at the window: passes {passes}, ratings {ratings}")
    if got and got.get("session", {}).get("complete") is not False:
        fail(f"session at the window: the summary says complete after Q: {got.get('session')}")
    r = subprocess.run([STATION, "--headless", "--session", session, "--db", db, "--json"], capture_output=True, text=True,
                       timeout=120)
    after = db_rows(db, "SELECT tp.label, p.status FROM pass p JOIN test_point tp ON tp.id = p.test_point_id ORDER BY p.id")
    if r.returncode != 0 or after != [("1231", "complete"), ("2231", "voided"), ("2231", "complete")]:
        fail(f"session resumed headless: exit {r.returncode} {r.stderr.strip()[-200:]}; passes {after}")


for label, fn in (("rated", case_rated), ("void", case_void), ("quit", case_quit), ("blind", case_blind),
                  ("no-rating", case_no_rating), ("session", case_session)):
    run_case(label, fn)
print(f"rating_contracts: screenshots and databases in {tmp}")
contract.finish("rating_contracts")
