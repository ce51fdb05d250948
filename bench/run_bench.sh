#!/bin/sh
# Runs every benchmark script in bench/ in turn. usage: bench/run_bench.sh BUILD_DIR
set -eu
B=${1:-build}
here=$(dirname "$0")
for s in "$here"/*.sh; do
  [ "$(basename "$s")" = run_bench.sh ] && continue
  echo "== $(basename "$s" .sh)"
  sh "$s" "$B"
done
