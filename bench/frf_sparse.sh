#!/bin/sh
# FRF of a P x Q lattice (default 317 x 316 = 100 172 DOFs) at NF frequencies
# (default 200): vibra's sparse direct path (1 and 2 threads) against the raw
# UMFPACK loop (the limit) and a SciPy spsolve loop (bench/frf_sparse_scipy.py;
# SciPy is timed on NF_PY frequencies, default NF, and scaled to NF), plus the
# sparse Newmark step time. Ratios > 1 mean vibra is slower.
# usage: bench/frf_sparse.sh BUILD_DIR [P Q NF NF_PY]
set -eu
B=${1:-build}
P=${2:-317}; Q=${3:-316}; NF=${4:-200}; NFPY=${5:-$NF}
PY=/usr/bin/python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
here=$(dirname "$0")
OPENBLAS_NUM_THREADS=1 "$B/bench_frf_sparse" "$P" "$Q" "$NF" --h "$T/h.txt" | tee "$T/out"
if $PY -c 'import scipy' 2>/dev/null; then
  head -n "$NFPY" "$T/h.txt" >"$T/hpy.txt"
  $PY "$here/frf_sparse_scipy.py" "$P" "$Q" "$NFPY" "$T/hpy.txt" "$NF" | tee "$T/py"
  sp=$(awk '$1=="scipy_s"{print $2}' "$T/py")
  lib=$(awk '$1=="lib1_s"{print $2}' "$T/out")
  awk -v s="$sp" -v l="$lib" -v nf="$NF" -v np="$NFPY" 'BEGIN {
    printf "scipy_s_scaled_to_%d %.4f\nscipy/lib1 %.3f\n", nf, s * nf / np, s * nf / np / l }'
else
  echo "(python3-scipy missing)" >&2
fi
