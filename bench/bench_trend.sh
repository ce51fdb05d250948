#!/bin/sh
# Trend queries over a million stored value rows (bench_trend.c): the time of
# one point's trend and of the alarm list with the store's value_trend index,
# the trend without it, and the ratio (how much the covering index buys).
# usage: bench/bench_trend.sh BUILD_DIR [M]   (M measurements a point, default 5000)
set -eu
B=${1:-build}
M=${2:-5000}
out=$("$B/bench_trend" "$M")
printf '%s\n' "$out"
with=$(printf '%s\n' "$out" | awk '$1 == "with" { print $4 }')
without=$(printf '%s\n' "$out" | awk '$1 == "without" { print $4 }')
awk -v a="$with" -v b="$without" 'BEGIN { printf "trend query: %.2f ms with the index (target < 50 ms), %.0fx faster than without\n", 1000 * a, b / a }'
