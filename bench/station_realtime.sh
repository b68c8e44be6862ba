#!/bin/sh
# Issue 13 item 9: reckon-station in real time under Xvfb (Mesa's llvmpipe),
# a visible 1024x768 window, the Kalman predictor, a pilot model at the
# stick, recorded to a session database: missed frames, estimator-and-predictor
# time per frame, render time per frame, stick-to-display latency.
#
#   bench/station_realtime.sh BUILD DURATION_S RATE_HZ [OUT.json]
#
# Starts its own Xvfb unless $DISPLAY is set. Prints one line of figures and
# writes the station's --json summary to OUT.json (default /tmp).
set -eu
BUILD=${1:?build folder}; DURATION=${2:-600}; RATE=${3:-30}
OUT=${4:-/tmp/station-realtime-$RATE.json}
DB=$(mktemp -u /tmp/station-realtime-XXXXXX.db)
XVFB_PID=
if [ -z "${DISPLAY:-}" ]; then
  exec 3>/tmp/station-realtime-display.$$
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
  XVFB_PID=$!
  for _ in $(seq 50); do [ -s /tmp/station-realtime-display.$$ ] && break; sleep 0.1; done
  DISPLAY=:$(cat /tmp/station-realtime-display.$$); export DISPLAY
fi
trap '[ -n "$XVFB_PID" ] && kill $XVFB_PID; rm -f /tmp/station-realtime-display.$$' EXIT
"$BUILD/apps/reckon-station/reckon-station" --pilot crossover --duration "$DURATION" --rate "$RATE" \
  --compensator kalman --delay 0.1 --db "$DB" --json > "$OUT"
python3 - "$OUT" "$DB" <<'PY'
import json, sqlite3, sys
s = json.load(open(sys.argv[1]))
con = sqlite3.connect(sys.argv[2])
n, missed = con.execute("SELECT COUNT(*), SUM(missed_deadline) FROM sample").fetchone()
e, r, l = s["estimator_us"], s["render_us"], s["stick_to_display_ms"]
print(f"{s['display_hz']} Hz, {s['frames']} frames: missed {s['missed_frames']} (db {missed} of {n}); "
      f"estimator+predictor median {e['median']:.2f} us, p99 {e['p99']:.2f} us, max {e['max']:.1f} us; "
      f"render median {r['median'] / 1000:.2f} ms, p99 {r['p99'] / 1000:.2f} ms, max {r['max'] / 1000:.2f} ms; "
      f"stick to display median {l['median']:.2f} ms, p99 {l['p99']:.2f} ms; loop late p99 {s['loop_late_ms']['p99']:.3f} ms; "
      f"renderer {s.get('gl_renderer', '?')}")
PY
