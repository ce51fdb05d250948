#!/bin/sh
# The lowest 10 modes of a 100 172-DOF 2-D lattice (316 x 317 masses and
# springs, fixed edges; not a chain): libvibra's sparse path
# (vb_modes_sparse_solve: CHOLMOD + ARPACK shift-invert Lanczos) against
# scipy.sparse.linalg.eigsh in shift-invert mode and against the raw
# ARPACK + CHOLMOD loop written directly in bench_modes_sparse.c (the bound).
# Each method runs in its own process, so its peak memory (getrusage maxrss)
# is its own; the factor's bytes are CHOLMOD's L. Best of RUNS times.
# Aims (issue 15): vibra >= 3x faster than SciPy, <= 1.2x the raw loop,
# peak memory within 2x of the factor's.
# usage: bench/modes_sparse.sh BUILD_DIR [P Q RUNS]
set -eu
B=${1:-build}
P=${2:-316}
Q=${3:-317}
RUNS=${4:-3}
PY=/usr/bin/python3
here=$(dirname "$0")
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
OPENBLAS_NUM_THREADS=1 "$B/bench_modes_sparse" "$P" "$Q" vibra "$RUNS" >"$T/vibra"
OPENBLAS_NUM_THREADS=1 "$B/bench_modes_sparse" "$P" "$Q" raw "$RUNS" >"$T/raw"
grep '^cpu:' "$T/vibra"
get() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }
sigma=$(get "$T/vibra" sigma)
if $PY -c 'import scipy' 2>/dev/null; then
  OPENBLAS_NUM_THREADS=1 $PY "$here/modes_sparse_scipy.py" "$P" "$Q" "$sigma" "$RUNS" >"$T/scipy"
else
  printf 'scipy_s nan\nmax_rel_err nan\nmaxrss_bytes 0\n' >"$T/scipy"
  echo "(python3-scipy missing: make bench-deps)" >&2
fi
echo "lattice $P x $Q: n = $(get "$T/vibra" n) DOFs, nnz(K upper) = $(get "$T/vibra" nnz_K), sigma = $sigma"
printf '%-8s %10s %12s %14s %18s %12s\n' method solve_s max_rel_err peak_rss_MB solve_rss_MB factor_MB
for m in vibra raw scipy; do
  awk -v m=$m -v t="$(get "$T/$m" solve_s)$(get "$T/$m" scipy_s)" -v e="$(get "$T/$m" max_rel_err)" \
      -v r="$(get "$T/$m" maxrss_bytes)" -v r0="$(get "$T/$m" rss_before_bytes)" \
      -v f="$(get "$T/vibra" factor_bytes)" 'BEGIN {
    printf "%-8s %10.4f %12s %14.1f %18.1f %12.1f\n", m, t, e, r / 1e6, (r - r0) / 1e6, f / 1e6 }'
done
echo "(solve_rss: peak resident memory minus that before the solves, i.e. with the model and matrices built)"
awk -v v="$(get "$T/vibra" solve_s)" -v r="$(get "$T/raw" solve_s)" -v s="$(get "$T/scipy" scipy_s)" \
    -v mv="$(get "$T/vibra" maxrss_bytes)" -v m0="$(get "$T/vibra" rss_before_bytes)" \
    -v f="$(get "$T/vibra" factor_bytes)" \
    -v a="$(get "$T/vibra" assemble_s)" 'BEGIN {
  printf "vibra assembly (vb_model_assemble_sparse): %.4f s (not in solve_s)\n", a
  printf "scipy/vibra %.2f (aim >= 3)   vibra/raw %.3f (aim <= 1.2)   vibra solve memory/factor %.2f (aim <= 2)\n",
    s / v, v / r, (mv - m0) / f }'
