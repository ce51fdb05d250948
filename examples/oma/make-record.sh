#!/bin/sh
# make-record.sh: a white-noise response record of oma-chain.yaml and its
# operational modal analysis, runnable at once:
#
#   sh examples/oma/make-record.sh [OUTDIR] [DURATION_S]
#
# Three independent Gaussian white-noise forces (unit standard deviation,
# sampled at 100 Hz, linear between samples, from a seeded generator in awk)
# act on m1, m2 and m3; `vibra simulate` (exact discretisation) gives the
# response, and `vibra oma` identifies the modes from the three displacement
# channels alone (default 600 s; the identified damping gets closer to
# 0.0123, 0.0171, 0.0238 with longer records, see docs/oma.md).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-oma-out}
dur=${2:-600}
vibra=${VIBRA:-vibra}
command -v "$vibra" >/dev/null 2>&1 || vibra="$here/../../build/vibra"
mkdir -p "$out"
for d in 1 2 3; do
  awk -v seed="$d" -v dur="$dur" 'BEGIN {
      srand(7919 * seed); n = int(dur * 100 + 0.5); pi = 3.141592653589793
      print "t_s,force_N"
      for (i = 0; i <= n; i++) {
          u1 = rand(); if (u1 < 1e-12) u1 = 1e-12; u2 = rand()
          printf "%.2f,%.6f\n", i / 100, sqrt(-2 * log(u1)) * cos(2 * pi * u2)
      }
  }' >"$out/force$d.csv"
done
{
  grep -v '^#' "$here/oma-chain.yaml"
  echo "loads:"
  for d in 1 2 3; do echo "  - {dof: m$d, table: {file: force$d.csv}}"; done
} >"$out/oma-chain-loaded.yaml"
"$vibra" simulate "$out/oma-chain-loaded.yaml" --duration "$dur" --dt 0.01 --write "$out/response.csv"
"$vibra" oma "$out/response.csv" --channels m1_disp_m,m2_disp_m,m3_disp_m --band 1:30 \
  --method ssi-cov
"$vibra" oma "$out/response.csv" --channels m1_disp_m,m2_disp_m,m3_disp_m --band 1:30 \
  --method efdd --format json >"$out/modes.json"
echo "wrote $out/response.csv and $out/modes.json"
