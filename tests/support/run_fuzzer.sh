#!/usr/bin/env bash
# Builds a libFuzzer target's small clang project (libFuzzer + ASan + UBSan)
# in BUILD_DIR and runs it for SECONDS from the project's seed corpus; the
# fuzz folders' run.sh call this.
#   run_fuzzer.sh PROJECT_DIR BUILD_DIR TARGET SECONDS MAX_LEN
set -euo pipefail
SRC=$1
BUILD=$2
TARGET=$3
SECS=$4
MAX_LEN=$5
CXX_BIN=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$CXX_BIN" ]; then echo "$TARGET: clang++ not found (scripts/setup.sh installs clang)"; exit 1; fi
cmake -S "$SRC" -B "$BUILD" -DCMAKE_CXX_COMPILER="$CXX_BIN" -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build "$BUILD" -j2 >/dev/null
mkdir -p "$BUILD/corpus"
cp "$SRC"/corpus/* "$BUILD/corpus/"
# -timeout: any single input taking over 5 s counts as a hang.
"$BUILD/$TARGET" -max_total_time="$SECS" -timeout=5 -rss_limit_mb=2048 -max_len="$MAX_LEN" \
  -print_final_stats=1 -artifact_prefix="$BUILD/" "$BUILD/corpus"
