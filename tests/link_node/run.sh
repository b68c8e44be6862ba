#!/usr/bin/env bash
# CTest entry for the node-mavlink check: run.sh WORKDIR RECKON [RECKON_UAV].
# Installs node-mavlink (pinned by package-lock.json) into WORKDIR with
# `npm ci` whenever node_modules is missing or the lock file changed, so a
# clean clone needs nothing but node and npm; then runs check.mjs there.
set -euo pipefail
SRC=$(cd "$(dirname "$0")" && pwd)
WORK=$1
shift
mkdir -p "$WORK"
if ! cmp -s "$SRC/package-lock.json" "$WORK/package-lock.json" || [ ! -d "$WORK/node_modules/node-mavlink" ]; then
  cp "$SRC/package.json" "$SRC/package-lock.json" "$WORK/"
  (cd "$WORK" && npm ci --no-audit --no-fund --loglevel=error)
fi
cp "$SRC/check.mjs" "$WORK/"
cd "$WORK"
exec node check.mjs "$@"
