#!/usr/bin/env bash
# Sets up, builds, and runs the main job on the built-in default aircraft.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
BUILD=${RECKON_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD" -j"$(nproc)" >/dev/null
"$BUILD/apps/reckon/reckon" model show --aircraft utility-uav
"$BUILD/apps/reckon/reckon" freq --aircraft utility-uav --delay 0 --w 0.5,1,2,4,8
# Handling-qualities prediction across the additional delays the flight test flew.
"$BUILD/apps/reckon/reckon" hq bandwidth --aircraft utility-uav --delays 0:0.2:0.05
"$BUILD/apps/reckon/reckon" hq bandwidth --aircraft utility-uav --delays 0:0.2:0.05 --compensator predictor
