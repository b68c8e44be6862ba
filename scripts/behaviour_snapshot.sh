#!/usr/bin/env bash
# Writes the outputs that a behaviour-preserving change must leave alone
# (issue 12): reckon reproduce hq|sim|link|stats --json and every example's
# simulate --json / --csv, one file each, into OUT_DIR. Compare two snapshots
# with scripts/behaviour_compare.py.
#   scripts/behaviour_snapshot.sh BUILD_DIR OUT_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:?usage: behaviour_snapshot.sh BUILD_DIR OUT_DIR}
OUT=${2:?usage: behaviour_snapshot.sh BUILD_DIR OUT_DIR}
R="$BUILD/apps/reckon/reckon"
mkdir -p "$OUT"
"$R" reproduce hq --json >"$OUT/reproduce_hq.json"
"$R" reproduce sim --json >"$OUT/reproduce_sim.json"
"$R" reproduce sim --pilot ocm --json >"$OUT/reproduce_sim_ocm.json"
"$R" reproduce link --json >"$OUT/reproduce_link.json"
"$R" reproduce stats --json >"$OUT/reproduce_stats.json"
for f in src/sim/examples/*.toml; do
  n=$(basename "$f" .toml)
  "$R" simulate "$f" --json >"$OUT/simulate_$n.json"
  "$R" simulate "$f" --csv "$OUT/simulate_$n.csv" >/dev/null
done
"$R" design sensitivity --aircraft utility-uav --delay 0.2 --json >"$OUT/design_sensitivity.json"
"$R" design lead-lag --aircraft utility-uav --delay 0.2 --json >"$OUT/design_lead_lag.json"
"$R" design velocity --aircraft utility-uav --delay 0.2 --json >"$OUT/design_velocity.json"
"$R" design predictor --aircraft utility-uav --delay 0.2 --json >"$OUT/design_predictor.json"
"$R" design kalman-predictor --aircraft utility-uav --delay 0.2 --json >"$OUT/design_kalman_predictor.json"
"$R" hq bandwidth --aircraft utility-uav --delays 0:0.2:0.05 --compensator predictor --json >"$OUT/hq_bandwidth_predictor.json"
"$R" hq neal-smith --aircraft utility-uav --delays 0:0.2:0.05 --compensator kalman --json >"$OUT/hq_neal_smith_kalman.json"
"$R" hq ocm --aircraft utility-uav --delay 0.1 --json >"$OUT/hq_ocm.json"
echo "snapshot written to $OUT"
