#!/bin/sh
# bench_store.sh: importing one-second measurements into the store (analysis included)
# against the same analyses written to separate files, end to end through the CLI, and
# the in-process comparison of bench_store (store vs one JSON file per measurement).
#
# usage: sh bench/bench_store.sh [VIBRA] [N (default 10000)] [N_FILES (default 1000)]
#                                [N_INPROC (default N)]
# Records: N one-second CSVs (fs 5120 Hz, t and acc_m_s2 columns, seeded numpy
# default_rng(2385)): a 1x line, noise and a bearing burst train, spread over the three
# points of a two-machine route as {machine}/{point}/{taken}.csv.
#   vibra store import    one process: read, analyse, store each file (one transaction,
#                         WAL, synchronous=FULL)
#   files                 per file `vibra levels --group 2 --format json` and `vibra analyze
#                         --rpm R [--bearing-geometry ...] --format json`, each into a file of
#                         its own (two processes per file): timed on the first N_FILES
#                         files and scaled to N (stated in the output)
# Prints the CPU, the times, the ratios.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
VIBRA=${1:-$here/../build/vibra}
N=${2:-10000}
NF=${3:-1000}
NI=${4:-$N}
[ "$NF" -le "$N" ] || NF=$N
BENCH=$(dirname "$VIBRA")/bench_store
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT

echo "== vibra store: import of $N one-second measurements =="
lscpu 2>/dev/null | grep -E '^(Model name|CPU\(s\))' | sed 's/^/cpu: /'
isa=$(grep -m1 -o -w -E 'avx512f|avx2|sse4_2' /proc/cpuinfo | sort -u | tr '\n' ' ')
echo "isa: $isa"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (other work on the machine skews the times)"

cat >"$W/route.yaml" <<'YAML'
machines:
  - name: pump-3
    rpm: 1480
    iso_group: 2
    foundation: rigid
    bearings:
      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}
    points:
      - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2, sensitivity: 1.0}
      - {name: DE-V, bearing: DE, direction: vertical, units: m/s2, sensitivity: 1.0}
  - name: fan-1
    rpm: 990
    iso_group: 2
    foundation: rigid
    points:
      - {name: NDE-A, direction: axial, units: m/s2, sensitivity: 1.0}
YAML

$PY - "$W/in" "$N" <<'PYEOF'
import os, sys, datetime
import numpy as np
root, n = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(2385)
fs = 5120
t = np.arange(fs) / fs
tcol = np.char.mod("%.6f", t)
pts = [("pump-3", "DE-H", 1480), ("pump-3", "DE-V", 1480), ("fan-1", "NDE-A", 990)]
t0 = datetime.datetime(2026, 1, 5, 8, 0, 0)
for m, p, _ in pts:
    os.makedirs(os.path.join(root, m, p), exist_ok=True)
for i in range(n):
    m, p, rpm = pts[i % 3]
    f1 = rpm / 60
    x = 2.0 * np.sin(2 * np.pi * f1 * t) + 0.3 * rng.standard_normal(fs)
    x += (0.05 + 1e-4 * i) * np.sin(2 * np.pi * 3000 * t) * (np.sin(2 * np.pi * 3.585 * f1 * t) > 0.95)
    stamp = (t0 + datetime.timedelta(hours=i // 3)).strftime("%Y-%m-%dT%H-%M-%S")
    with open(os.path.join(root, m, p, stamp + ".csv"), "w") as f:
        f.write("t,acc_m_s2\n")
        f.write("\n".join(a + "," + b for a, b in zip(tcol, np.char.mod("%.6g", x))))
        f.write("\n")
PYEOF
echo "files: $N CSV, $(du -sh "$W/in" | cut -f1)"

timed() { # timed LABEL CMD...: wall and CPU (user + sys, children included) into $T, $C
  label=$1; shift
  /usr/bin/time -f "%e %U %S" -o "$W/time" "$@" >"$W/out" 2>"$W/err" ||
    { echo "$label failed: $(tail -3 "$W/err")"; exit 1; }
  T=$(awk '{print $1}' "$W/time"); C=$(awk '{print $2 + $3}' "$W/time")
  printf '%-34s %9.2f s wall %9.2f s CPU\n' "$label" "$T" "$C"
}

"$VIBRA" store init "$W/s.db" --route "$W/route.yaml" >/dev/null
timed "vibra store import ($N)" "$VIBRA" store import "$W/s.db" "$W/in"; ti=$T; ci=$C
cat "$W/out"
echo "store: $(du -h "$W/s.db" | cut -f1) for $N measurements"

# the files way: two processes per file, each result in a file of its own
find "$W/in" -name '*.csv' | sort | head -n "$NF" >"$W/list"
cat >"$W/files.sh" <<SH
mkdir -p "$W/out_files"
i=0
while read -r f; do
  i=\$((i + 1))
  case "\$f" in
    */pump-3/*) a="--rpm 1480 --bearing-geometry n=9,d=7.94,D=39.04,angle=0" ;;
    *) a="--rpm 990" ;;
  esac
  "$VIBRA" levels "\$f" --group 2 --format json >"$W/out_files/\$i.levels.json"
  "$VIBRA" analyze "\$f" \$a --format json >"$W/out_files/\$i.analyze.json" 2>/dev/null
done <"$W/list"
SH
timed "levels + analyze to files ($NF)" sh "$W/files.sh"; tf=$T; cf=$C
awk -v ti="$ti" -v ci="$ci" -v tf="$tf" -v cf="$cf" -v n="$N" -v nf="$NF" 'BEGIN {
  sf = n / nf
  printf "files, scaled to %d (x%.1f):        %9.2f s wall %9.2f s CPU%s\n", n, sf, tf * sf, cf * sf,
    (sf > 1 ? "  (timed on " nf " files)" : "")
  printf "per measurement: import %.2f ms, files %.2f ms (wall)\n", 1e3 * ti / n, 1e3 * tf / nf
  printf "ratio files / import: %.2f wall, %.2f CPU\n", tf * sf / ti, cf * sf / ci }'

if [ -x "$BENCH" ]; then
  echo "== in-process (bench_store $NI): analysis alone, + store, + one JSON file each =="
  "$BENCH" "$NI"
fi
