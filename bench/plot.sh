#!/bin/sh
# Drawing a three-series log-log figure: vb_plot_write (input checks, house theme,
# hand-drawn ticks, grid and legend, write through a temporary file) against raw
# PLplot calls on the same cairo device (the limit). Best of 5 each; ratio > 1
# means vibra is slower. usage: bench/plot.sh BUILD_DIR
set -eu
B=${1:-build}
[ -x "$B/bench_plot" ] || { echo "bench_plot not built"; exit 0; }
"$B/bench_plot" 10 svg | grep '^cpu:' # the machine (bench/bench_cpu.h)
printf '%8s %4s %10s %10s %8s\n' n ext vibra_s raw_s ratio
for n in 1000 100000; do
  for ext in svg png pdf; do
    out=$("$B/bench_plot" $n $ext)
    v=$(echo "$out" | awk '$1=="vibra_s"{print $2}')
    r=$(echo "$out" | awk '$1=="raw_s"{print $2}')
    printf '%8s %4s %10s %10s %8.2f\n' $n $ext "$v" "$r" "$(awk -v a="$v" -v b="$r" 'BEGIN{print a/b}')"
  done
done
