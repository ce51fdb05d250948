#!/bin/sh
# LSCF pole sweep (src/ident/ema_lscf.c) on 100 FRFs x 4000 lines, model orders
# 2..80 step 2, one reference and a three-reference variant (100 responses x 3
# references = 300 FRFs), against the same algorithm in NumPy
# (bench/lscf_numpy.py: the normal equations formed from the data matrices,
# numpy.linalg.eig per order) and the raw BLAS cost of forming the normal
# equations that way (dsyrk + dgemm per response: the bound for any
# implementation that builds them from the data matrices; vibra builds them from
# cos/sin transforms). pyOMA2 and sdypy-EMA are run when importable. BLAS runs
# single-threaded on both sides; OPENBLAS_CORETYPE/L2_SIZE are unset for the
# run. Prints best-of-3 times, the ratios (>1: vibra faster) and how far
# vibra's and NumPy's poles are from each other and from the true ones.
# usage: bench/bench_ema.sh BUILD_DIR
set -eu
B=${1:-build}
PY=/usr/bin/python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
here=$(dirname "$0")
run() { OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$@"; }
run "$B/bench_ema" 100 1 200 4 | grep '^cpu:'
for lib in pyoma2 sdypy; do
  if $PY -c "import $lib" 2>/dev/null; then echo "$lib: importable (not wired into this benchmark)"
  else echo "$lib: not installed here (no comparison)"; fi
done
printf '%5s %6s %10s %10s %12s %11s %11s\n' refs frfs lib_s numpy_s blas_build_s numpy/lib blas/lib
for r in 1 3; do
  run "$B/bench_ema" 100 $r 4000 80 --dump "$T" >"$T/out"
  lib=$(awk '$1=="lib_s"{print $2}' "$T/out")
  blas=$(awk '$1=="blas_build_s"{print $2}' "$T/out")
  if $PY -c 'import numpy' 2>/dev/null; then
    run $PY "$here/lscf_numpy.py" "$T" 80 >"$T/np"
    np_s=$(awk '$1=="numpy_s"{print $2}' "$T/np")
    printf '%5s %6s %10s %10s %12s %11.1f %11.1f\n' $r $((100 * r)) "$lib" "$np_s" "$blas" \
      "$(awk -v a="$lib" -v b="$np_s" 'BEGIN { print b / a }')" \
      "$(awk -v a="$lib" -v b="$blas" 'BEGIN { print b / a }')"
    grep -v numpy_s "$T/np" | sed 's/^/      /'
  else
    printf '%5s %6s %10s %10s %12s\n' $r $((100 * r)) "$lib" "(no numpy)" "$blas"
  fi
done
