#!/bin/sh
# FRF of a P x Q lattice (default 317 x 316 = 100 172 DOFs, fixed edges; the
# model of bench/modes_sparse.sh) at NF frequencies in [0.1, 5] Hz (default
# 200; STRIDE s > 1 takes every s-th point of that grid, a documented subset
# for a busy machine): vibra's sparse direct path (vb_frf_sparse_eval, 1 and
# 2 threads) against the raw UMFPACK loop (bench_frf_sparse.c, one thread) and
# SciPy's fastest sparse direct route (bench/frf_sparse_scipy.py: spsolve,
# splu or splu in symmetric mode, chosen on the first frequency), on the same
# frequencies and the same complex matrix. Each method runs in its own
# process, its peak memory measured by /usr/bin/time (max RSS); the methods
# are interleaved RUNS times (default 1) and the best wall time of each is
# kept, with the 1-minute load average at its start. Then the sparse Newmark
# step time. OPENBLAS_NUM_THREADS=1 for every process. Ratios > 1 mean vibra
# is faster (scipy/vibra) or slower (vibra/raw).
# usage: bench/frf_sparse.sh BUILD_DIR [P Q NF STRIDE RUNS]
set -eu
B=${1:-build}
P=${2:-317}; Q=${3:-316}; NF=${4:-200}; S=${5:-1}; RUNS=${6:-1}
PY=/usr/bin/python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
here=$(dirname "$0")
export OPENBLAS_NUM_THREADS=1
get() { awk -v k="$2" '$1 == k { print $2; exit }' "$1"; }
# run NAME CMD...: one timed process; keeps NAME's output of its fastest run
run() {
  name=$1; shift
  /usr/bin/time -f '%M' -o "$T/rss" "$@" >"$T/cur" || { echo "$name failed" >&2; exit 1; }
  echo "maxrss_kb $(tail -n 1 "$T/rss")" >>"$T/cur"
  w=$(awk '$1 == "wall_s" || $1 == "scipy_s" { print $2; exit }' "$T/cur")
  printf '%-8s run %d: %8.2f s  load %s\n' "$name" "$r" "$w" "$(get "$T/cur" load1)"
  if [ ! -f "$T/$name" ] || awk -v a="$w" -v b="$(awk '$1 == "wall_s" || $1 == "scipy_s" { print $2; exit }' "$T/$name")" \
       'BEGIN { exit !(a < b) }'; then
    cp "$T/cur" "$T/$name"
    [ ! -f "$T/h_cur.txt" ] || cp "$T/h_cur.txt" "$T/h_$name.txt"
  fi
  rm -f "$T/h_cur.txt"
}
have_scipy=0
$PY -c 'import scipy' 2>/dev/null && have_scipy=1 || echo "(python3-scipy missing: make bench-deps)" >&2
route=auto
r=1
while [ "$r" -le "$RUNS" ]; do
  run vibra1 "$B/bench_frf_sparse" "$P" "$Q" "$NF" lib --threads 1 --stride "$S" --h "$T/h_cur.txt"
  run vibra2 "$B/bench_frf_sparse" "$P" "$Q" "$NF" lib --threads 2 --stride "$S"
  run raw "$B/bench_frf_sparse" "$P" "$Q" "$NF" raw --stride "$S" --h "$T/h_cur.txt"
  if [ $have_scipy = 1 ]; then
    run scipy $PY "$here/frf_sparse_scipy.py" "$P" "$Q" "$NF" --stride "$S" --route "$route" \
      --h "$T/h_vibra1.txt"
    [ "$route" != auto ] || grep '^route_' "$T/cur" | tr '\n' ' ' | sed 's/ $//' >"$T/routes"
    route=$(get "$T/scipy" route)
  fi
  r=$((r + 1))
done
grep '^cpu:' "$T/vibra1"
echo "lattice $P x $Q: n = $(get "$T/vibra1" n) DOFs, nnz(K upper) = $(get "$T/vibra1" nnz_upper)," \
  "$(get "$T/vibra1" frequencies) frequencies (stride $S on the $NF-point grid in [0.1, 5] Hz), best of $RUNS"
printf '%-8s %10s %10s %12s %12s %8s\n' method wall_s cpu_s per_freq_s peak_rss_MB load1
for m in vibra1 vibra2 raw scipy; do
  [ -f "$T/$m" ] || continue
  awk -v m=$m -v w="$(get "$T/$m" wall_s)$(get "$T/$m" scipy_s)" \
      -v c="$(get "$T/$m" cpu_s)$(get "$T/$m" scipy_cpu_s)" -v f="$(get "$T/$m" per_freq_s)" \
      -v r="$(get "$T/$m" maxrss_kb)" -v l="$(get "$T/$m" load1)" 'BEGIN {
    printf "%-8s %10.3f %10.3f %12.4f %12.1f %8s\n", m, w, c, f, r / 1024, l }'
done
# largest difference of two "f re im" files, relative to max |H| of the first
diff_h() {
  paste "$1" "$2" | awk '{ d = sqrt(($2 - $5)^2 + ($3 - $6)^2); h = sqrt($2^2 + $3^2)
    if (d > dm) dm = d; if (h > hm) hm = h } END { printf "%.3g", dm / hm }'
}
w1=$(get "$T/vibra1" wall_s); w2=$(get "$T/vibra2" wall_s); wr=$(get "$T/raw" wall_s)
echo "vibra vs raw UMFPACK loop: max |dH| / max |H| = $(diff_h "$T/h_vibra1.txt" "$T/h_raw.txt")"
awk -v a="$w1" -v b="$w2" -v r="$wr" 'BEGIN {
  printf "vibra1/raw %.3f   vibra1/vibra2 %.2f (speed-up of 2 threads)\n", a / r, a / b }'
if [ -f "$T/scipy" ]; then
  echo "scipy route: $(get "$T/scipy" route) (chosen on the first frequency: $(cat "$T/routes"))"
  echo "vibra vs scipy: max |dH| / max |H| = $(get "$T/scipy" max_rel_err)," \
    "max pointwise |dH| / |H| = $(get "$T/scipy" max_pointwise_rel_err)"
  awk -v a="$w1" -v b="$w2" -v s="$(get "$T/scipy" scipy_s)" 'BEGIN {
    printf "scipy/vibra1 %.2f   scipy/vibra2 %.2f\n", s / a, s / b }'
fi
"$B/bench_frf_sparse" "$P" "$Q" "$NF" newmark | grep '^newmark'
