#!/bin/sh
# run.sh: every benchmark script in turn. Usage: sh bench/run.sh BUILD_DIR
set -eu
build=${1:-build}
dir=$(dirname "$0")
for s in "$dir"/*.sh; do
  [ "$(basename "$s")" = run.sh ] && continue
  echo "== $(basename "$s")"
  sh "$s" "$build"
done
