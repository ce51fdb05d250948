#!/bin/sh
# json_output.sh: `vibra modes MODEL --format json` of a 2000-DOF chain, the
# command as a whole and phase by phase, against the same command before
# issue 15 (printf %.17g numbers) and against LAPACK alone on the same
# matrices (issue 15, item 5: "JSON output >= 3x today's").
#
# Usage: sh bench/json_output.sh BUILD_DIR [OLD_BUILD_DIR]
#   BUILD_DIR      this tree's Release build (vibra, bench_json_output)
#   OLD_BUILD_DIR  a Release build of the commit before the shortest-digits
#                  change (fa48a7d) with bench/bench_json_output.c copied into
#                  its bench/ folder; without it the script builds one from
#                  `git archive` into a temporary folder (several minutes).
# Environment: N (DOFs, default 2000), ROUNDS (default 3), OPENBLAS_NUM_THREADS
#   (default 1: the machine is shared; set it to compare threaded runs),
#   PREV (a third build, e.g. of the commit before the latest writer changes,
#   timed in the same rounds and shown as prev).
#
# Each round runs old and new one after the other (interleaved), so both see
# the same load; the best of the rounds is kept. Times are wall seconds and
# process CPU seconds (user + sys, every thread), the CPU ones being the fair
# figure on a loaded machine. Phases (bench_json_output): read_yaml, assemble,
# modal_solve (eigensolver and post-processing), write_json (fopen, write,
# fclose of the file: the "output phase"), and eig_picked, the LAPACK routine
# vibra uses for these matrices called alone: the bound the command cannot beat.
# Last, the JSON of both runs is parsed with Python's json module and every
# number compared: the new digits must read back to the same doubles as the
# old %.17g ones.
set -eu
build=${1:?usage: sh bench/json_output.sh BUILD_DIR [OLD_BUILD_DIR]}
old=${2:-}
n=${N:-2000}
rounds=${ROUNDS:-3}
py=${PYTHON:-/usr/bin/python3}
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

if [ -z "$old" ]; then
  echo "building the commit before the change (fa48a7d) in $dir/old ..."
  mkdir -p "$dir/old/src"
  git -C "$here/.." archive fa48a7d | tar -x -C "$dir/old/src"
  cp "$here/bench_json_output.c" "$dir/old/src/bench/"
  cmake -S "$dir/old/src" -B "$dir/old/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$dir/old/build" -j2 --target vibra bench_json_output >/dev/null
  old=$dir/old/build
fi

"$build/bench_json_output" 2>/dev/null | grep '^cpu:' || true
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg), OPENBLAS_NUM_THREADS=$OPENBLAS_NUM_THREADS"
{
  echo "name: chain of $n masses"
  echo "masses:"
  i=1; while [ $i -le "$n" ]; do echo "  - {dof: m$i, m: 1.$((i % 97 + 100))}"; i=$((i + 1)); done
  echo "springs:"
  echo "  - {between: [ground, m1], k: 1000.5}"
  i=2; while [ $i -le "$n" ]; do echo "  - {between: [m$((i - 1)), m$i], k: 1$((i % 89 + 100)).25}"; i=$((i + 1)); done
} >"$dir/chain.yaml"

# whole WHO BIN: one run of the command into $dir/WHO.json; appends "wall cpu" to $dir/WHO.whole
whole() {
  /usr/bin/time -o "$dir/time.txt" -f '%e %U %S' "$2/vibra" modes "$dir/chain.yaml" --format json \
    >"$dir/$1.json"
  awk '{ print $1, $2 + $3 }' "$dir/time.txt" >>"$dir/$1.whole"
}
# phases WHO BIN: bench_json_output once (best of 1) appending its phase lines to $dir/WHO.phases
phases() {
  "$2/bench_json_output" "$dir/chain.yaml" "$dir/$1.phase.json" --repeat 1 >"$dir/out.txt"
  grep '^phase' "$dir/out.txt" >>"$dir/$1.phases"
  awk '$1 == "eig_picked" && NF == 2 { print $2 }' "$dir/out.txt" >"$dir/routine"
}
prev=${PREV:-}
r=1
while [ $r -le "$rounds" ]; do
  whole old "$old"
  [ -z "$prev" ] || whole prev "$prev"
  whole new "$build"
  phases old "$old"
  [ -z "$prev" ] || phases prev "$prev"
  phases new "$build"
  r=$((r + 1))
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"

# best WHO: "name wall cpu" per phase and for the whole command, best of the rounds
best() {
  awk '{ n = $2; if (!(n in w) || $3 < w[n]) w[n] = $3; if (!(n in c) || $4 < c[n]) c[n] = $4 }
       END { for (n in w) print n, w[n], c[n] }' "$dir/$1.phases"
  awk 'NR == 1 || $1 < w { w = $1 } NR == 1 || $2 < c { c = $2 }
       END { print "whole_command", w, c }' "$dir/$1.whole"
}
best old >"$dir/old.best"
best new >"$dir/new.best"
mb_old=$(awk -v s="$(wc -c <"$dir/old.json")" 'BEGIN { printf "%.1f", s / 1e6 }')
mb_new=$(awk -v s="$(wc -c <"$dir/new.json")" 'BEGIN { printf "%.1f", s / 1e6 }')
echo "== modes --format json, $n-DOF chain: old $mb_old MB (%.17g), new $mb_new MB (shortest) =="
echo "best of $rounds rounds, seconds: phase  old_wall old_cpu  new_wall new_cpu  ratio_wall ratio_cpu"
for p in read_yaml assemble modal_solve write_json whole_command eig_picked; do
  o=$(awk -v p=$p '$1 == p { print $2, $3 }' "$dir/old.best")
  w=$(awk -v p=$p '$1 == p { print $2, $3 }' "$dir/new.best")
  echo "$p $o $w" | awk '{ printf "%-14s %8.3f %8.3f  %8.3f %8.3f  %6.2f %6.2f\n", $1, $2, $3, $4, $5,
                           $2 / $4, $3 / $5 }'
done
awk 'FNR == NR { o[$1] = $3; next } { c[$1] = $3 }
  END {
    printf "ratio output phase (write_json) old/new: %.2f (aim >= 3)\n", o["write_json"] / c["write_json"];
    printf "ratio whole command old/new: %.2f (aim >= 3)\n", o["whole_command"] / c["whole_command"];
    printf "whole command now / dense eigensolver alone (LAPACK, the bound): %.2f\n",
           c["whole_command"] / c["eig_picked"];
    printf "best possible whole-command ratio with everything but LAPACK free: %.2f\n",
           o["whole_command"] / c["eig_picked"];
    printf "new whole command, cpu seconds: eigensolver %.3f, rest of modal_solve %.3f, output %.3f, " \
           "read + assemble %.3f, other (start-up, exit, second model read) %.3f\n",
           c["eig_picked"], c["modal_solve"] - c["eig_picked"], c["write_json"],
           c["read_yaml"] + c["assemble"],
           c["whole_command"] - c["modal_solve"] - c["write_json"] - c["read_yaml"] - c["assemble"] }' \
  "$dir/old.best" "$dir/new.best"
if [ -n "$prev" ]; then
  best prev >"$dir/prev.best"
  echo "prev ($prev), best of $rounds rounds, seconds: phase wall cpu, and old_cpu/prev_cpu, prev_cpu/new_cpu"
  for p in write_json whole_command modal_solve eig_picked; do
    awk -v p=$p 'FILENAME ~ /\/old\.best$/ && $1 == p { o = $3 } FILENAME ~ /\/prev\.best$/ && $1 == p { w = $2; c = $3 }
      FILENAME ~ /\/new\.best$/ && $1 == p { n = $3 }
      END { printf "prev %-14s %8.3f %8.3f  %6.2f %6.2f\n", p, w, c, o / c, c / n }' \
      "$dir/old.best" "$dir/prev.best" "$dir/new.best"
  done
fi
echo "LAPACK routine vibra picks here: $(cat "$dir/routine")"

"$py" - "$dir/old.json" "$dir/new.json" <<'PY'
import json, math, sys
old, new = (json.load(open(p)) for p in sys.argv[1:3])
count = 0
def same(a, b, where):
    global count
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), where
        for k in a:
            same(a[k], b[k], where + "." + k)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, where + "[%d]" % i)
    elif isinstance(a, float) or isinstance(b, float):
        assert float(a) == float(b) and math.copysign(1, a) == math.copysign(1, b), \
            "%s: %r vs %r" % (where, a, b)
        count += 1
    else:
        assert a == b, "%s: %r vs %r" % (where, a, b)
same(old, new, "$")
print("round trip: %d numbers of the new JSON equal the old %%.17g ones bit for bit" % count)
PY
