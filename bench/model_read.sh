#!/bin/sh
# Reading large models: a 100 000-DOF chain and 2-D grid as lumped YAML, and the
# grid's stiffness as a Matrix Market file, by libvibra (bench_model_read) and
# by scipy.io.mmread (bench/mmread_scipy.py) on the same file in the same run.
# Prints best-of-3 times and the ratio mmread/vibra (> 1: vibra is faster).
# usage: bench/model_read.sh BUILD_DIR [N]
set -eu
B=${1:-build}
N=${2:-100000}
PY=/usr/bin/python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
here=$(dirname "$0")
"$B/bench_model_read" "$N" --dir "$T" | tee "$T/out"
if $PY -c 'import scipy' 2>/dev/null; then
  $PY "$here/mmread_scipy.py" "$T/grid-K.mtx" | tee "$T/py"
  awk '$1 == "mtx_s" { v = $2 } $1 == "mmread_s" { s = $2 }
       END { printf "ratio mmread_s/mtx_s %.2f\n", s / v }' "$T/out" "$T/py"
else
  echo "scipy not installed: no mmread comparison"
fi
