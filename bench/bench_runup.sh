#!/bin/sh
# bench_runup.sh: order tracking of 10 minutes at 51.2 kHz (30 720 000
# samples, synthesised in each program): vibra (bench_runup) against the
# SciPy resampling implementation of the same pipeline (bench/runup_scipy.py),
# both measured in this run, each under /usr/bin/time -v for its peak memory.
# Usage: sh bench/bench_runup.sh BUILD_DIR [MINUTES]
# SciPy comes from Debian's /usr/bin/python3 (python3-scipy).
set -eu
build=${1:-build}
min=${2:-10}
here=$(dirname "$0")
tv=$(mktemp) ts=$(mktemp)
trap 'rm -f "$tv" "$ts"' EXIT
/usr/bin/time -v "$build/bench_runup" --minutes "$min" >"$tv.out" 2>"$tv"
/usr/bin/time -v /usr/bin/python3 "$here/runup_scipy.py" --minutes "$min" >"$ts.out" 2>"$ts"
cat "$tv.out" "$ts.out"
rss() { awk -F': ' '/Maximum resident set size/ { printf "%.1f", $2 / 1024 }' "$1"; }
echo "peak memory (time -v): vibra $(rss "$tv") MB, scipy $(rss "$ts") MB"
v=$(awk '$1 == "vibra" && $3 == "s" { print $2; exit }' "$tv.out")
s=$(awk '$1 == "scipy" && $3 == "s" { print $2; exit }' "$ts.out")
cv=$(awk '$1 == "vibra" && $2 == "cpu" { print $3; exit }' "$tv.out")
cs=$(awk '$1 == "scipy" && $2 == "cpu" { print $3; exit }' "$ts.out")
awk -v v="$v" -v s="$s" 'BEGIN { printf "ratio scipy/vibra wall time %.3f (aim >= 5)\n", s / v }'
awk -v v="$cv" -v s="$cs" 'BEGIN { printf "ratio scipy/vibra cpu time %.3f (less sensitive to other jobs on the machine)\n", s / v }'
rm -f "$tv.out" "$ts.out"
