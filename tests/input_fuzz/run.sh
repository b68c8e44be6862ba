#!/usr/bin/env bash
# Builds the input-reader fuzzer with clang (libFuzzer + ASan + UBSan) in
# BUILD_DIR and runs it for SECONDS (default 30) from the seed corpus.
#   run.sh BUILD_DIR [SECONDS]
set -euo pipefail
SRC=$(cd "$(dirname "$0")" && pwd)
BUILD=$1
SECS=${2:-30}
CXX_BIN=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$CXX_BIN" ]; then echo "input fuzz: clang++ not found (scripts/setup.sh installs clang)"; exit 1; fi
cmake -S "$SRC" -B "$BUILD" -DCMAKE_CXX_COMPILER="$CXX_BIN" -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build "$BUILD" -j2 >/dev/null
mkdir -p "$BUILD/corpus"
cp "$SRC"/corpus/* "$BUILD/corpus/"
# -timeout: any single input taking over 5 s counts as a hang.
"$BUILD/fuzz_inputs" -max_total_time="$SECS" -timeout=5 -rss_limit_mb=2048 -max_len=4096 \
  -print_final_stats=1 -artifact_prefix="$BUILD/" "$BUILD/corpus"
