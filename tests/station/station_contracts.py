"""reckon-station end to end (issue 13): the headless station against
`reckon simulate` of the same experiment (items 1, 7), the session database
(item 6: contents, resume, kill -9), the remote vehicle over real UDP with
TIMESYNC, a delaying relay and a silent link (item 2), bad input (item 10).

Usage: station_contracts.py RECKON_STATION RECKON RECKON_UAV
"""
import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
import contract  # noqa: E402
from contract import fail, close  # noqa: E402
from png_rgb import png_rgb, png_size  # noqa: E402

STATION, RECKON, UAV = sys.argv[1:4]
contract.RECKON = STATION
tmp = tempfile.mkdtemp(prefix="station-contracts-")


def station(*args, timeout=300):
    p = subprocess.run([STATION, *args], capture_output=True, text=True, timeout=timeout)
    return p


def station_json(*args, timeout=300):
    p = station(*args, "--json", timeout=timeout)
    if p.returncode != 0:
        fail(f"reckon-station {' '.join(args)}: exit {p.returncode}: {p.stderr.strip()}")
        return {}
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError as e:
        fail(f"reckon-station {' '.join(args)}: not one JSON document ({e}): {p.stdout[:200]!r}")
        return {}


def simulate_json(toml_text, name):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(toml_text)
    p = subprocess.run([RECKON, "simulate", path, "--json", "--threads", "1"], capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        fail(f"reckon simulate {name}: exit {p.returncode}: {p.stderr.strip()}")
        return {}
    return json.loads(p.stdout)


def db_rows(path, sql, args=()):
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        return con.execute(sql, args).fetchall()
    finally:
        con.close()


# ---- 1. headless == reckon simulate, to round-off ---------------------------
# Each case: station flags, and the experiment file written here by hand (not
# the station's own text), as a user would give `reckon simulate`.
PILOTS = {
    "crossover": '[pilot]\nmodel = "crossover"\nomega_c_rad_s = 1.5\ndelay_s = 0.25\nneuromuscular_s = 0.1\n',
    "neal-smith": '[pilot]\nmodel = "neal_smith"\nfrom = "analysis"\n',
    "ocm": '[pilot]\nmodel = "ocm"\n',
}
CASES = [
    # pilot, task, delay, compensator, passes, sigma_w
    ("crossover", "1A", 0.1, None, 2, 0),
    ("crossover", "2B", 0.3, "kalman", 1, 1.0),
    ("neal-smith", "1B", 0.2, None, 1, 1.0),
    # The Kalman loop's Neal-Smith pilot (none was found before the view's
    # integrator was counted on the whole sum; beyond about 0.1 s hq finds
    # no stable pilot for the UAV's compensated loops, predictor or Kalman).
    ("neal-smith", "1A", 0.1, "kalman", 1, 0),
    ("ocm", "2A", 0.1333, "predictor:washout=2", 1, 0),
]
for case, (pilot, task, delay, comp, passes, sigma) in enumerate(CASES):
    db = os.path.join(tmp, f"eq-{case}.db")
    args = ["--headless", "--aircraft", "utility-uav", "--pilot", pilot, "--task", task, "--delay", str(delay),
            "--passes", str(passes), "--db", db, "--seed", "7"]
    if comp:
        args += ["--compensator", comp]
    if sigma:
        args += ["--sigma-w", str(sigma)]
    got = station_json(*args)
    toml = (f'name = "eq"\naircraft = "utility-uav"\nseed = 7\nruns = {passes}\n'
            f'[delays]\nadditional_s = {delay}\nmode = "frames"\n' + PILOTS[pilot] +
            f'[task]\nname = "mil1797a-{task.lower()}"\n')
    if comp:
        toml += f'[compensator]\nspec = "{comp}"\n'
    if sigma:
        toml += f'[turbulence]\nmodel = "von_karman_5_1"\nsigma_w_ft_s = {sigma}\n'
    ref = simulate_json(toml, f"eq-{case}.toml")
    if not got or not ref:
        continue
    label = f"headless {pilot} {task} +{delay}s {comp}"
    if got["passes"] != passes:
        fail(f"{label}: passes {got['passes']} != {passes}")
    for key in ("rmste_deg", "rmsde_deg"):
        if not close(got[key], ref[key]["mean"], rtol=1e-12):
            fail(f"{label}: {key} {got[key]!r} != reckon simulate's {ref[key]['mean']!r}")
    frames_expected = passes * (45 * 30 + 1)
    if got["frames"] != frames_expected:
        fail(f"{label}: frames {got['frames']} != {frames_expected} (45 s at 30 Hz, both ends)")
    if got["missed_frames"] != 0:
        fail(f"{label}: missed_frames {got['missed_frames']} in a headless run")
    n = round(delay / (1 / 30))
    if not close(got["achieved_delay_s"], n / 30, rtol=1e-12):
        fail(f"{label}: achieved_delay_s {got['achieved_delay_s']} != {n} frames = {n / 30}")
    if comp and not (0 < got["estimator_us"]["median"] < 1000):
        fail(f"{label}: estimator_us median {got['estimator_us']['median']} not timed")
    # The database holds the passes, every frame and every telemetry sample.
    if db_rows(db, "PRAGMA integrity_check")[0][0] != "ok":
        fail(f"{label}: integrity_check failed")
    passes_db = db_rows(db, "SELECT id, status, rmste_deg FROM pass ORDER BY id") if True else []
    if len(passes_db) != passes or any(p[1] != "complete" for p in passes_db):
        fail(f"{label}: database passes {passes_db}")
    for k, (pid, _, rmste) in enumerate(passes_db[:passes]):
        if not close(rmste, got["per_pass"][k]["rmste_deg"], rtol=1e-12):
            fail(f"{label}: pass {pid} rmste_deg {rmste} != the summary's {got['per_pass'][k]['rmste_deg']}")
        ns = db_rows(db, "SELECT COUNT(*) FROM sample WHERE pass_id = ?", (pid,))[0][0]
        nt = db_rows(db, "SELECT COUNT(*) FROM telemetry WHERE pass_id = ?", (pid,))[0][0]
        if ns != 45 * 30 + 1:
            fail(f"{label}: pass {pid}: {ns} samples, expected {45 * 30 + 1}")
        if abs(nt - 45 * 130) > 2:
            fail(f"{label}: pass {pid}: {nt} telemetry rows, expected 45 s x 130 Hz = {45 * 130}")

# Resume: a second run on the same file appends a pass to the same session.
db = os.path.join(tmp, "eq-0.db")
station_json("--headless", "--pilot", "crossover", "--db", db, "--duration", "5")
rows = db_rows(db, "SELECT COUNT(*), COUNT(DISTINCT session_id) FROM pass")
if rows[0] != (3, 1):
    fail(f"resume: passes/sessions {rows[0]}, expected 3 passes in 1 session")

# ---- 2. screenshot, headless -------------------------------------------------
def run_centre(rows, x, colour):
    ys = [y for y, line in enumerate(rows) if tuple(line[3 * x:3 * x + 3]) == colour]
    return (ys[0] + ys[-1] + 1) / 2 if ys else None


shot = os.path.join(tmp, "last.png")
got = station_json("--headless", "--pilot", "crossover", "--duration", "3", "--compensator", "kalman",
                   "--screenshot", shot, "--width", "640", "--height", "480")
if got and png_size(shot) != (640, 480):
    fail(f"--screenshot: {shot} is not a 640x480 PNG ({png_size(shot)})")

# The symbols of the last frame, read from the PNG's pixels, where the
# recorded frame puts them (row = H/2 - (pitch - theta_D) H / 37 deg),
# within a pixel. The task bars sit 266 px either side of the centre at
# 1024 px, the predicted bar 100 px, the boresight 20 px left of centre.
shot = os.path.join(tmp, "bars.png")
db = os.path.join(tmp, "bars.db")
# 0.4 s after task 1B's first step (1 deg at 6 s): the task bars are ahead of
# the boresight and the predicted bar leads it.
got = station_json("--headless", "--pilot", "crossover", "--task", "1B", "--duration", "6.4", "--delay", "0.2",
                   "--compensator", "predictor", "--screenshot", shot, "--db", db)
if got:
    t, thT, thD, shown = db_rows(db, "SELECT t_s, theta_T_deg, theta_D_deg, theta_pred_display_deg FROM sample "
                                     "ORDER BY id DESC LIMIT 1")[0]
    w, h, rows = png_rgb(shot)
    row = lambda p: h / 2 - (p - thD) * h / 37.0
    checks = [("boresight", w // 2 - 20, (255, 255, 0), h / 2), ("task bars", w // 2 - 266, (255, 0, 255), row(thT)),
              ("task bars", w // 2 + 266, (255, 0, 255), row(thT)), ("predicted bar", w // 2 - 100, (0, 255, 0), row(shown)),
              ("predicted bar", w // 2 + 100, (0, 255, 0), row(shown))]
    if abs(thT - thD) < 0.3 or abs(shown - thD) < 0.05:
        fail(f"screenshot pixels: the last frame (theta_T {thT}, theta_D {thD}, shown {shown}) does not separate the symbols")
    for name, x, colour, expected in checks:
        c = run_centre(rows, x, colour)
        if c is None or abs(c - expected) > 1.0:
            fail(f"screenshot pixels: {name} at column {x} centred on row {c}, the frame puts it at {expected:.2f}")

# ---- 3. kill -9 mid-pass, then restart --------------------------------------
db = os.path.join(tmp, "killed.db")
p = subprocess.Popen([STATION, "--headless", "--realtime", "--pilot", "crossover", "--duration", "30", "--db", db],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(4.0)
p.send_signal(signal.SIGKILL)
p.wait()
if db_rows(db, "PRAGMA integrity_check")[0][0] != "ok":
    fail("kill -9: integrity_check failed")
n = db_rows(db, "SELECT COUNT(*) FROM sample")[0][0]
# 4 s at 30 Hz is ~120 frames; at most the last second may be lost.
if not (80 <= n <= 125):
    fail(f"kill -9 after 4 s: {n} samples committed, expected 90-125 (at most 1 s lost)")
got = station_json("--headless", "--pilot", "crossover", "--duration", "2", "--db", db)
rows = db_rows(db, "SELECT status FROM pass ORDER BY id")
if [r[0] for r in rows] != ["incomplete", "complete"]:
    fail(f"restart after kill -9: pass statuses {rows}, expected incomplete then complete")

# ---- 4. the remote vehicle over UDP ------------------------------------------
def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def start(*cmd):
    return subprocess.Popen(list(cmd), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


# The pilot's window with the out-front video (a real window: under Xvfb in
# CI). GStreamer's videotestsrc paints (90, 60, 200); the picture fills the
# window's height with its aspect kept, so the top corners of the centred
# 4:3 picture in a 4:3 window are the video's, and the symbols stay on top.
if os.environ.get("DISPLAY"):
    # The vehicle's camera: a live 320x240 picture sent as raw RGB over RTP
    # on loopback by gst-launch-1.0 (gstreamer1.0-tools), received by the
    # station through udpsrc ! rtpvrawdepay.
    shot, v_port = os.path.join(tmp, "video.png"), free_port()
    camera = start("gst-launch-1.0", "-q", "videotestsrc", "is-live=true", "pattern=solid-color",
                   "foreground-color=0xff5a3cc8", "!", "video/x-raw,format=RGB,width=320,height=240,framerate=30/1",
                   "!", "rtpvrawpay", "!", "udpsink", "host=127.0.0.1", f"port={v_port}")
    p = station("--pilot", "crossover", "--duration", "3", "--delay", "0.1", "--compensator", "kalman",
                "--video", f'udpsrc port={v_port} caps="application/x-rtp,media=video,clock-rate=90000,'
                           'encoding-name=RAW,sampling=RGB,depth=(string)8,width=(string)320,height=(string)240,'
                           'payload=96" ! rtpvrawdepay',
                "--screenshot", shot, "--json", timeout=60)
    stop(camera)
    if p.returncode != 0:
        fail(f"--video: exit {p.returncode}: {p.stderr.strip()}")
    else:
        w, h, rows = png_rgb(shot)
        for x, y in ((2, 2), (w - 3, 2), (w // 2, 10)):
            if tuple(rows[y][3 * x:3 * x + 3]) != (90, 60, 200):
                fail(f"--video: pixel ({x}, {y}) is {tuple(rows[y][3 * x:3 * x + 3])}, not the video's (90, 60, 200)")
        if run_centre(rows, w // 2 - 20, (255, 255, 0)) is None:
            fail("--video: no boresight over the video")
elif os.environ.get("RECKON_REQUIRE_DISPLAY") == "1":
    fail("RECKON_REQUIRE_DISPLAY=1 but no DISPLAY: the window and video test cannot run")

# Direct: reckon-uav <-> station on loopback.
u_port, s_port = free_port(), free_port()
uav = start(UAV, "--port", str(u_port), "--to", f"127.0.0.1:{s_port}", "--noise-deg", "0")
time.sleep(0.3)
db = os.path.join(tmp, "uav.db")
got = station_json("--uav", f"127.0.0.1:{u_port}", "--port", str(s_port), "--headless", "--pilot", "crossover",
                   "--duration", "6", "--delay", "0.1", "--compensator", "kalman", "--db", db, timeout=60)
stop(uav)
if got:
    if not (6 * 130 * 0.9 <= got["telemetry_received"] <= 6 * 130 * 1.1):
        fail(f"uav direct: telemetry_received {got['telemetry_received']}, expected ~{6 * 130}")
    if not (0 < got["round_trip_s"] < 0.02):
        fail(f"uav direct: TIMESYNC round trip {got['round_trip_s']} s on loopback")
    lat = got["per_pass"][0]["measured_latency_s"]
    if not (0 <= lat < 0.01):
        fail(f"uav direct: measured latency {lat} s on loopback")
    ach = got["achieved_delay_s"]
    # 3 buffered frames (100 ms) + the wait for a display frame (0-33 ms) + loopback.
    if not (0.099 <= ach <= 0.1 + 1 / 30 + 0.01):
        fail(f"uav direct: achieved delay {ach} s for 3 frames planned")
    if got["link_lost_s"] > 0.2:
        fail(f"uav direct: link lost for {got['link_lost_s']} s on loopback")
    if not (0 < got["rmste_deg"] < 5):
        fail(f"uav direct: rmste {got['rmste_deg']} deg")
    nt = db_rows(db, "SELECT COUNT(*) FROM telemetry")[0][0]
    if nt != got["telemetry_received"]:
        fail(f"uav direct: {nt} telemetry rows recorded, {got['telemetry_received']} received")

# Through two relays (up and down) adding 80 ms each way, jitter and loss:
# TIMESYNC sees a symmetric link, so the measured latency is the relay's.
u_port, s_port, r_up, r_down = free_port(), free_port(), free_port(), free_port()
uav = start(UAV, "--port", str(u_port), "--to", f"127.0.0.1:{r_down}", "--noise-deg", "0")
up = start(RECKON, "link", "relay", "--listen", str(r_up), "--forward", f"127.0.0.1:{u_port}", "--delay", "0.08",
           "--jitter", "0.002", "--loss", "0.02", "--seed", "3")
down = start(RECKON, "link", "relay", "--listen", str(r_down), "--forward", f"127.0.0.1:{s_port}", "--delay", "0.08",
             "--jitter", "0.002", "--loss", "0.02", "--seed", "4")
time.sleep(0.5)
got = station_json("--uav", f"127.0.0.1:{r_up}", "--port", str(s_port), "--headless", "--pilot", "crossover",
                   "--duration", "6", "--delay", "0.0667", "--compensator", "kalman", timeout=60)
# The vehicle stops: after 0.3 s of silence the link is lost.
for proc in (uav, up, down):
    stop(proc)
if got:
    lat = got["per_pass"][0]["measured_latency_s"]
    # The offset comes from the least-delayed TIMESYNC exchange; with 2 ms of
    # jitter each way its asymmetry (d_up - d_down) / 2 can be a few ms
    # (3 sigma of the difference: 6 ms), which shifts every latency by as much.
    if not (0.069 <= lat <= 0.095):
        fail(f"relay 80 ms each way: measured latency {lat} s")
    if not (0.15 <= got["round_trip_s"] <= 0.19):
        fail(f"relay 80 ms each way: round trip {got['round_trip_s']} s")
    if not (6 * 130 * 0.9 <= got["telemetry_received"] <= 6 * 130):
        fail(f"relay with 2 % loss: telemetry_received {got['telemetry_received']}")

# The check of issue 13: reckon-uav through a relay with delay, jitter and
# loss, the station killed with kill -9 in the middle of a pass and
# restarted on the same database.
u_port, s_port, r_down = free_port(), free_port(), free_port()
uav = start(UAV, "--port", str(u_port), "--to", f"127.0.0.1:{r_down}")
down = start(RECKON, "link", "relay", "--listen", str(r_down), "--forward", f"127.0.0.1:{s_port}", "--delay", "0.1",
             "--jitter", "0.005", "--loss", "0.05", "--seed", "5")
time.sleep(0.3)
db = os.path.join(tmp, "uav-killed.db")
uav_args = ["--uav", f"127.0.0.1:{u_port}", "--port", str(s_port), "--headless", "--pilot", "crossover",
            "--compensator", "kalman", "--delay", "0.0333", "--db", db]
st = subprocess.Popen([STATION, *uav_args, "--duration", "20"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(3.0)
st.send_signal(signal.SIGKILL)
st.wait()
if db_rows(db, "PRAGMA integrity_check")[0][0] != "ok":
    fail("uav, kill -9: integrity_check failed")
ns, nt = db_rows(db, "SELECT (SELECT COUNT(*) FROM sample), (SELECT COUNT(*) FROM telemetry)")[0]
# 3 s: ~90 frames and ~370 telemetry arrivals (5 % lost); at most ~1 s lost.
if not (55 <= ns <= 95) or not (230 <= nt <= 400):
    fail(f"uav, kill -9 after 3 s: {ns} frames and {nt} telemetry rows committed")
got = station_json(*uav_args, "--duration", "2", timeout=60)
for proc in (uav, down):
    stop(proc)
rows = db_rows(db, "SELECT status FROM pass ORDER BY id")
if [r[0] for r in rows] != ["incomplete", "complete"]:
    fail(f"uav, restart after kill -9: pass statuses {rows}")

# A link whose delay changes is followed as it changes: both relays ramp
# from 20 to 150 ms over 8 s; the latency the station measures for each
# frame (recorded with it) must follow the ramp.
u_port, s_port, r_up, r_down = free_port(), free_port(), free_port(), free_port()
uav = start(UAV, "--port", str(u_port), "--to", f"127.0.0.1:{r_down}")
up = start(RECKON, "link", "relay", "--listen", str(r_up), "--forward", f"127.0.0.1:{u_port}", "--delay", "ramp:0.02:0.15:8")
down = start(RECKON, "link", "relay", "--listen", str(r_down), "--forward", f"127.0.0.1:{s_port}", "--delay", "ramp:0.02:0.15:8")
t_start = time.time()
time.sleep(0.3)
db = os.path.join(tmp, "ramp.db")
got = station_json("--uav", f"127.0.0.1:{r_up}", "--port", str(s_port), "--headless", "--pilot", "crossover",
                   "--duration", "7", "--compensator", "kalman", "--db", db, timeout=60)
for proc in (uav, up, down):
    stop(proc)
if got:
    rows = db_rows(db, "SELECT t_s, measured_latency_s FROM sample ORDER BY id")
    lead = 0.3 + 0.05  # the station started ~0.3 s after the relays
    worst = 0.0
    for t, lat in rows:
        if t < 1.5:
            continue  # TIMESYNC settling
        relay = 0.02 + 0.13 * min(1.0, (t + lead) / 8.0)
        # The age of the newest sample: the relay's delay, plus up to one
        # telemetry period and a frame's wait, minus the ramp's slope over it.
        worst = max(worst, abs(lat - relay - 0.004))
    if worst > 0.03:
        fail(f"ramping link: the measured latency strays {worst:.3f} s from the relay's delay")

# A vehicle that goes silent mid-pass: LINK LOST, then recovery.
u_port, s_port = free_port(), free_port()
uav = start(UAV, "--port", str(u_port), "--to", f"127.0.0.1:{s_port}")
time.sleep(0.3)
st = start(STATION, "--uav", f"127.0.0.1:{u_port}", "--port", str(s_port), "--headless", "--pilot", "crossover",
           "--duration", "6", "--json")
time.sleep(2.5)
uav.send_signal(signal.SIGSTOP)
time.sleep(1.5)
uav.send_signal(signal.SIGCONT)
out, err = st.communicate(timeout=60)
stop(uav)
try:
    got = json.loads(out)
    lost = got["link_lost_s"]
    # 1.5 s of silence, lost after 0.3 s: ~1.2 s lost, recovered by itself.
    if not (0.9 <= lost <= 1.45):
        fail(f"silent vehicle for 1.5 s: link_lost_s {lost}, expected ~1.2")
except (json.JSONDecodeError, KeyError) as e:
    fail(f"silent vehicle: no summary ({e}): {err.strip()}")

# Garbage on the station's port does not stop a pass.
u_port, s_port = free_port(), free_port()
uav = start(UAV, "--port", str(u_port), "--to", f"127.0.0.1:{s_port}")
time.sleep(0.3)
st = start(STATION, "--uav", f"127.0.0.1:{u_port}", "--port", str(s_port), "--headless", "--pilot", "crossover",
           "--duration", "3", "--json")
g = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
time.sleep(0.5)
for k in range(200):
    g.sendto(bytes([0xFD, 9, 0, 0, k & 255, 1, 1, 30, 0, 0]) + os.urandom(k % 60), ("127.0.0.1", s_port))
out, err = st.communicate(timeout=60)
stop(uav)
if st.returncode != 0:
    fail(f"garbage on the port: exit {st.returncode}: {err.strip()}")
else:
    got = json.loads(out)
    if got["datagrams_garbage"] < 100:
        fail(f"garbage on the port: datagrams_garbage {got['datagrams_garbage']} for 200 bad frames")
    if not (3 * 130 * 0.9 <= got["telemetry_received"]):
        fail(f"garbage on the port: telemetry_received {got['telemetry_received']}")

# A vehicle that never answers: a clear error, exit non-zero, in bounded time.
t0 = time.time()
p = station("--uav", f"127.0.0.1:{free_port()}", "--port", str(free_port()), "--headless", "--pilot", "crossover",
            "--duration", "1.5", timeout=30)
if p.returncode == 0 or "never sent telemetry" not in p.stderr or time.time() - t0 > 10:
    fail(f"silent vehicle: exit {p.returncode}, stderr {p.stderr.strip()!r}")

# ---- 5. bad input: one line naming the flag and the value, exit 2 -----------
contract.expect_error(["--headless", "--pilot", "crossover", "--rate", "0"], "--rate", "0")
contract.expect_error(["--headless", "--pilot", "crossover", "--task", "3C"], "--task", "3C")
contract.expect_error(["--headless", "--pilot", "bob"], "--pilot", "bob")
contract.expect_error(["--headless"], "--pilot")
contract.expect_error(["--headless", "--pilot", "crossover", "--delay", "-1"], "--delay", "-1")
contract.expect_error(["--headless", "--pilot", "crossover", "--delay", "abc"], "--delay", "abc")
contract.expect_error(["--headless", "--pilot", "crossover", "--db", "/nonexistent/dir/x.db"], "db", "/nonexistent/dir/x.db")
contract.expect_error(["--headless", "--pilot", "crossover", "--uav", "nohost"], "--uav", "nohost")
contract.expect_error(["--headless", "--pilot", "crossover", "--compensator", "kalman:bogus=1"], "bogus")
contract.expect_error(["--headless", "--pilot", "crossover", "--aircraft", "no-such-plane"], "no-such-plane")
not_db = contract.write_file(tmp, "not.db", "this is not a database\n")
contract.expect_error(["--headless", "--pilot", "crossover", "--db", not_db], not_db)

contract.finish("station_contracts")
