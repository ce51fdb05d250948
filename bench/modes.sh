#!/bin/sh
# Modal analysis of fixed-free chains (500 and 2000 DOF, random m and k, seed 2385):
# libvibra and `vibra modes` against LAPACKE_dsygvd (the limit the issue names),
# LAPACKE_dstevd (the raw call vibra's chain path reduces to) and
# scipy.linalg.eigh(K, M). Prints best-of-N times and ratios (>1 means vibra is slower).
# usage: bench/modes.sh BUILD_DIR
set -eu
B=${1:-build}
PY=/usr/bin/python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
here=$(dirname "$0")
best_cli() { # best wall time of vibra modes over 3 runs
  best=""
  for i in 1 2 3; do
    s=$(date +%s.%N); "$B/vibra" modes "$1" --format json >/dev/null; e=$(date +%s.%N)
    best=$(awk -v a="$best" -v s="$s" -v e="$e" 'BEGIN { t = e - s; print (a == "" || t < a) ? t : a }')
  done
  echo "$best"
}
"$B/bench_modes" 2 | grep '^cpu:' # the machine (bench/bench_cpu.h)
printf '%6s %10s %10s %10s %10s %10s | %9s %9s %9s %9s\n' n lib_s cli_s dsygvd_s dstevd_s scipy_s \
  lib/dsygvd lib/dstevd lib/scipy cli/scipy
for n in 500 2000; do
  "$B/bench_modes" $n --yaml "$T/chain.yaml" --raw "$T/chain.raw" >"$T/out"
  lib=$(awk '$1=="lib_s"{print $2}' "$T/out")
  gv=$(awk '$1=="dsygvd_s"{print $2}' "$T/out")
  st=$(awk '$1=="dstevd_s"{print $2}' "$T/out")
  cli=$(best_cli "$T/chain.yaml")
  if $PY -c 'import scipy' 2>/dev/null; then
    sp=$($PY "$here/modes_scipy.py" "$T/chain.raw" 3 | awk '{print $2}')
  else
    sp=nan; echo "(python3-scipy missing: make bench-deps)" >&2
  fi
  awk -v n=$n -v l=$lib -v c=$cli -v g=$gv -v s=$st -v p=$sp 'BEGIN {
    printf "%6d %10.4f %10.4f %10.4f %10.4f %10.4f | %9.3f %9.3f %9.3f %9.3f\n",
      n, l, c, g, s, p, l/g, l/s, l/p, c/p }'
done
