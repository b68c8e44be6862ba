#!/usr/bin/env bash
# One point of each criterion (bench_hq_points), this tree against an earlier
# commit, side by side: the earlier tree is checked out in a worktree, the
# same benchmark file is built against it, and the two binaries run in turn
# ROUNDS times; the figure per benchmark is the least CPU time of the rounds
# (the machine's noise only ever adds time) and the ratio earlier / now.
#   bench/hq_points_against.sh BUILD_DIR REV [ROUNDS]
# e.g. bench/hq_points_against.sh build 894357f 8   (894357f: main before issue 15)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:?usage: hq_points_against.sh BUILD_DIR REV [ROUNDS]}
REV=${2:?usage: hq_points_against.sh BUILD_DIR REV [ROUNDS]}
ROUNDS=${3:-8}
NOW="$BUILD/bench/bench_hq_points"
[ -x "$NOW" ] || { echo "hq_points_against.sh: $NOW not built (cmake --build $BUILD --target bench_hq_points)" >&2; exit 2; }
OLD_TREE=${RECKON_OLD_TREE:-/tmp/reckon-bench-$REV}
if [ ! -d "$OLD_TREE" ]; then git worktree add --detach "$OLD_TREE" "$REV" >/dev/null; fi
cp bench/bench_hq_points.cc "$OLD_TREE/bench/"
if ! grep -q bench_hq_points "$OLD_TREE/bench/CMakeLists.txt"; then
  cat >>"$OLD_TREE/bench/CMakeLists.txt" <<'CMAKE'
add_executable(bench_hq_points bench_hq_points.cc)
target_link_libraries(bench_hq_points PRIVATE reckon_hq reckon_airframe benchmark::benchmark)
CMAKE
fi
cmake -S "$OLD_TREE" -B "$OLD_TREE/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$OLD_TREE/build" -j"$(nproc)" --target bench_hq_points >/dev/null
OLD="$OLD_TREE/build/bench/bench_hq_points"
run() { "$1" --benchmark_min_time=0.5 --benchmark_format=csv 2>/dev/null | awk -F, 'NR>1{gsub(/"/,"",$1); print $1, $4, $5}'; }
for r in $(seq "$ROUNDS"); do
  run "$OLD" | sed 's/^/old /'
  run "$NOW" | sed 's/^/now /'
done | awk '
  { key = $2; t = $3; unit[key] = $4
    if ($1 == "old") { if (!(key in old) || t < old[key]) old[key] = t }
    else { if (!(key in now) || t < now[key]) now[key] = t } }
  END { for (k in old) printf "%-20s %s %10.4g %s  now %10.4g %s  %.1fx\n", k, "'"$REV"'", old[k], unit[k], now[k], unit[k], old[k] / now[k] }'
