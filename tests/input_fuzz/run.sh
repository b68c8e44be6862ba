#!/usr/bin/env bash
# Builds the input-reader fuzzer with clang (libFuzzer + ASan + UBSan) in
# BUILD_DIR and runs it for SECONDS (default 30) from the seed corpus.
#   run.sh BUILD_DIR [SECONDS]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
exec "$HERE/../support/run_fuzzer.sh" "$HERE" "$1" fuzz_inputs "${2:-30}" 4096
