#!/bin/sh
# The Python interface's per-call overhead against the same C calls (issue 15, 8d):
# bench_python_overhead (C loop) and bench/python_overhead.py (the vibra package),
# µs per call and ratios. usage: bench/python_overhead.sh BUILD_DIR [N]
set -eu
B=${1:-build}
N=${2:-10000}
PY=/usr/bin/python3
if ! $PY -c 'import numpy' 2>/dev/null; then
  echo "(python3-numpy missing: make bench-deps)" >&2
  exit 0
fi
OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $PY "$(dirname "$0")/python_overhead.py" "$B" "$N"
