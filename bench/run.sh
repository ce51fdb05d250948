#!/bin/sh
# Runs every benchmark script (bench/bench_*.sh) in turn. Usage: sh bench/run.sh BUILD_DIR
set -u
B=${1:-build}
D=$(dirname "$0")
for s in "$D"/bench_*.sh; do
  echo "== $(basename "$s")"
  sh "$s" "$B" || echo "(failed: $s)"
done
