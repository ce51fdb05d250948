#!/bin/sh
# The lowest 10 modes of a 100 172-DOF 2-D lattice (316 x 317 masses and
# springs, fixed edges; not a chain): libvibra's sparse path
# (vb_modes_sparse_solve: CHOLMOD + ARPACK shift-invert Lanczos) against
# scipy.sparse.linalg.eigsh in shift-invert mode and against the raw
# ARPACK + CHOLMOD loop written directly in bench_modes_sparse.c (the bound).
# All three start Lanczos from the same vector with the same shift, ncv and
# tolerance, so they do the same iterations. Each method runs in its own
# process, so its peak memory (getrusage maxrss) is its own; the factor's bytes
# are CHOLMOD's L. The three are interleaved RUNS times (the machine may be
# shared: a slow spell hits all three alike) and the best time of each is kept;
# the load average is printed before and after.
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
get() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }
have_scipy=1
$PY -c 'import scipy' 2>/dev/null || { have_scipy=0; echo "(python3-scipy missing: make bench-deps)" >&2; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
# keep, per method, the run with the smallest time
keep() { # method file time-key
  if [ ! -f "$T/$1" ] || awk -v a="$(get "$3" "$2")" -v b="$(get "$T/$1" "$2")" 'BEGIN { exit !(a < b) }'; then
    cp "$3" "$T/$1"
  fi
}
r=0
sigma=
while [ $r -lt "$RUNS" ]; do
  OPENBLAS_NUM_THREADS=1 "$B/bench_modes_sparse" "$P" "$Q" vibra 1 >"$T/run"
  keep vibra solve_s "$T/run"
  sigma=$(get "$T/run" sigma)
  OPENBLAS_NUM_THREADS=1 "$B/bench_modes_sparse" "$P" "$Q" raw 1 >"$T/run"
  keep raw solve_s "$T/run"
  if [ $have_scipy = 1 ]; then
    OPENBLAS_NUM_THREADS=1 $PY "$here/modes_sparse_scipy.py" "$P" "$Q" "$sigma" 1 >"$T/run"
    keep scipy scipy_s "$T/run"
  fi
  r=$((r + 1))
done
[ $have_scipy = 1 ] || printf 'scipy_s nan\nmax_rel_err nan\nmaxrss_bytes 0\n' >"$T/scipy"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
grep '^cpu:' "$T/vibra"
echo "lattice $P x $Q: n = $(get "$T/vibra" n) DOFs, nnz(K upper) = $(get "$T/vibra" nnz_K), sigma = $sigma; best of $RUNS interleaved runs"
printf '%-8s %10s %10s %12s %14s %18s %12s\n' method solve_s cpu_s max_rel_err peak_rss_MB solve_rss_MB factor_MB
for m in vibra raw scipy; do
  awk -v m=$m -v t="$(get "$T/$m" solve_s)$(get "$T/$m" scipy_s)" -v e="$(get "$T/$m" max_rel_err)" \
      -v c="$(get "$T/$m" solve_cpu_s)" \
      -v r="$(get "$T/$m" maxrss_bytes)" -v r0="$(get "$T/$m" rss_before_bytes)" \
      -v f="$(get "$T/vibra" factor_bytes)" 'BEGIN {
    printf "%-8s %10.4f %10.4f %12s %14.1f %18.1f %12.1f\n", m, t, c, e, r / 1e6, (r - r0) / 1e6, f / 1e6 }'
done
echo "(cpu_s: processor time of the best run, all threads; solve_rss: peak resident memory minus that"
echo " before the solves, i.e. with the model and matrices built)"
awk -v v="$(get "$T/vibra" solve_s)" -v r="$(get "$T/raw" solve_s)" -v s="$(get "$T/scipy" scipy_s)" \
    -v mv="$(get "$T/vibra" maxrss_bytes)" -v m0="$(get "$T/vibra" rss_before_bytes)" \
    -v f="$(get "$T/vibra" factor_bytes)" -v cv="$(get "$T/vibra" solve_cpu_s)" \
    -v cr="$(get "$T/raw" solve_cpu_s)" -v cs="$(get "$T/scipy" solve_cpu_s)" \
    -v a="$(get "$T/vibra" assemble_s)" 'BEGIN {
  printf "vibra assembly (vb_model_assemble_sparse): %.4f s (not in solve_s)\n", a
  printf "scipy/vibra %.2f (aim >= 3)   vibra/raw %.3f (aim <= 1.2)   vibra solve memory/factor %.2f (aim <= 2)\n",
    s / v, v / r, (mv - m0) / f
  printf "processor time: scipy/vibra %.2f   vibra/raw %.3f\n", cs / cv, cv / cr }'
