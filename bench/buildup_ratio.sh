#!/usr/bin/env bash
# The headline result asked of model pilots (issue 14 item 6): each
# catalogue aircraft's session tau_d,max (the 3-of-6 rule over six
# crossover-model pilots' build-ups) without and with the Kalman predictor,
# and their ratio. Flies examples/sessions/buildup.toml headless per aircraft.
# Usage: bench/buildup_ratio.sh BUILD_DIR [OUT_DIR]
set -euo pipefail
build=${1:?usage: bench/buildup_ratio.sh BUILD_DIR [OUT_DIR]}
out=${2:-$(mktemp -d)}
mkdir -p "$out"
here=$(cd "$(dirname "$0")/.." && pwd)
station="$build/apps/reckon-station/reckon-station"
printf '%-14s %12s %12s %7s %6s\n' aircraft "none (ms)" "kalman (ms)" ratio "s"
for ac in $("$build/apps/reckon/reckon" model list | awk '{print $1}'); do
  db="$out/buildup-$ac.db"
  rm -f "$db" "$db-wal" "$db-shm"
  t0=$(date +%s.%N)
  "$station" --headless --session "$here/examples/sessions/buildup.toml" --aircraft "$ac" --db "$db" --json \
    2>"$out/buildup-$ac.log" >"$out/buildup-$ac.json"
  t1=$(date +%s.%N)
  python3 - "$out/buildup-$ac.json" "$ac" "$(echo "$t1 - $t0" | bc)" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
b = {x["objective"]: x for x in d["session"]["build_up"]}
f = lambda v: "-" if v is None else f"{v:.0f}"
r = b[2].get("ratio_to_first")
print(f"{sys.argv[2]:<14} {f(b[1]['tau_d_max_ms']):>12} {f(b[2]['tau_d_max_ms']):>12} {('-' if r is None else f'{r:.2f}'):>7} {float(sys.argv[3]):6.1f}")
PY
done
