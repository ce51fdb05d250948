#!/bin/sh
# numio.sh: number text at disk speed (issue 15, item 5), measured in this run.
#   CSV ingest of a 127 MB one-column file of 15 M samples: vibra's reader alone,
#   `vibra levels` as a whole, pandas.read_csv (and numpy.loadtxt with LOADTXT=1);
#   JSON output: `vibra modes --format json` of a 2000-DOF chain (111 MB with
#   %.17g), the JSON writer alone with %.17g vs now, the raw parse/format rates.
# Usage: sh bench/numio.sh BUILD_DIR [BEFORE_VIBRA]
#   BEFORE_VIBRA: a vibra binary built before this change, timed on the same jobs.
# Times are process CPU seconds (single-threaded work; on an idle machine they
# equal wall seconds, and they stay meaningful on a shared one), best of 3.
# pandas comes from Debian's /usr/bin/python3 (python3-pandas, BENCH_PKGS).
set -eu
build=${1:-build}
before=${2:-}
py=${PYTHON:-/usr/bin/python3}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
here=$(dirname "$0")

cpu_of() { # cpu_of CMD...: best user+sys seconds of 3 runs, output to /dev/null
  best=""
  for r in 1 2 3; do
    /usr/bin/time -o "$dir/time.txt" -f '%U %S' "$@" >/dev/null 2>&1
    t=$(tail -1 "$dir/time.txt" | awk '{ print $1 + $2 }')
    best=$(awk -v a="$best" -v b="$t" 'BEGIN { print (a == "" || b < a) ? b : a }')
  done
  echo "$best"
}

"$build/bench_numio" gen-csv "$dir/big.csv" 15000000 | grep '^cpu:'
mb=$(awk -v s="$(wc -c <"$dir/big.csv")" 'BEGIN { printf "%.1f", s / 1e6 }')
echo "== CSV ingest: $mb MB, 15 000 000 samples =="
"$build/bench_numio" csv "$dir/big.csv" | grep -v '^cpu:' | tee "$dir/reader.txt"
tr=$(awk '{ print $2 }' "$dir/reader.txt")
tl=$(cpu_of "$build/vibra" levels "$dir/big.csv" --fs 10000)
echo "vibra_levels $tl $(awk -v m="$mb" -v t="$tl" 'BEGIN { printf "%.1f MB/s", m / t }')"
if [ -n "$before" ]; then
  tb=$(cpu_of "$before" levels "$dir/big.csv" --fs 10000)
  echo "before_levels $tb $(awk -v m="$mb" -v t="$tb" 'BEGIN { printf "%.1f MB/s", m / t }')"
fi
if [ "${LOADTXT:-0}" = 1 ]; then lt=--loadtxt; else lt=; fi
"$py" "$here/numio_pandas.py" "$dir/big.csv" $lt | tee "$dir/pandas.txt"
tp=$(awk '$1 == "pandas_read_csv" { print $2 }' "$dir/pandas.txt")
awk -v r="$tr" -v l="$tl" -v p="$tp" -v m="$mb" 'BEGIN {
  printf "ratio pandas/vibra_reader %.2f (aim >= 2), reader %.0f MB/s (aim >= 150)\n", p / r, m / r;
  printf "ratio pandas/vibra_levels %.2f (the whole command: reader + levels)\n", p / l }'
if [ -n "$before" ]; then
  awk -v b="$tb" -v l="$tl" 'BEGIN { printf "ratio levels before/now %.2f\n", b / l }'
fi

echo "== JSON output: modes of a 2000-DOF chain =="
{
  echo "name: chain of 2000 masses"
  echo "masses:"
  i=1; while [ $i -le 2000 ]; do echo "  - {dof: m$i, m: 1.$((i % 97 + 100))}"; i=$((i + 1)); done
  echo "springs:"
  echo "  - {between: [ground, m1], k: 1000.5}"
  i=2; while [ $i -le 2000 ]; do echo "  - {between: [m$((i - 1)), m$i], k: 1$((i % 89 + 100)).25}"; i=$((i + 1)); done
} >"$dir/chain.yaml"
"$build/vibra" modes "$dir/chain.yaml" --format json >"$dir/now.json"
tn=$(cpu_of "$build/vibra" modes "$dir/chain.yaml" --format json)
echo "vibra_modes_json $tn s, $(awk -v s="$(wc -c <"$dir/now.json")" 'BEGIN { printf "%.1f MB", s / 1e6 }')"
if [ -n "$before" ]; then
  "$before" modes "$dir/chain.yaml" --format json >"$dir/before.json"
  tb=$(cpu_of "$before" modes "$dir/chain.yaml" --format json)
  echo "before_modes_json $tb s, $(awk -v s="$(wc -c <"$dir/before.json")" 'BEGIN { printf "%.1f MB", s / 1e6 }')"
  awk -v b="$tb" -v n="$tn" 'BEGIN {
    printf "ratio modes json before/now %.2f (the whole command: the 2000-DOF eigensolution is most of it; the writer alone: json_17g/json_numconv below)\n", b / n }'
fi
"$build/bench_numio" rates | grep -v '^cpu:'
