#!/usr/bin/env bash
# Sets up, builds, and runs the main job: `reckon study` on the built-in
# default aircraft (the thesis's Utility UAV). Prints the report's path and
# its summary lines; the report is reckon-study/report.html.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
BUILD=${RECKON_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD" -j"$(nproc)" >/dev/null
# How much added delay the Utility UAV stands, uncompensated and with the
# lead/lag, state-predictor and Kalman-predictor compensators: Bandwidth,
# Neal-Smith and OCM against the flight test's delays, the Level crossings,
# simulated tracking, robustness (docs/guide.md reads it section by section).
"$BUILD/apps/reckon/reckon" study --aircraft utility-uav --out "${RECKON_STUDY_DIR:-reckon-study}"
