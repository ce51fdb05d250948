#!/bin/sh
# make-signal.sh: write a synthetic machine-vibration record as CSV (no
# reference data needed), for the examples and `make demo`.
#
# usage: sh examples/make-signal.sh [OUT.csv] [SECONDS] [FS_HZ]
# Columns: time_s, acc_m_s2 (the unit in the name, as vibra writes it).
# Content: a shaft at 1480 rpm (24.667 Hz) with
# unbalance (1x velocity 4 mm/s rms, 2x 0.6 mm/s), outer-race impacts of a
# bearing with BPFO = 3.5848 x shaft (88.42 Hz) ringing at 3.2 kHz, and
# uniform noise (seeded, so the file is the same every time).
out=${1:-signal.csv}
secs=${2:-4}
fs=${3:-12800}
awk -v secs="$secs" -v fs="$fs" 'BEGIN {
  srand(1); pi = 3.14159265358979; fr = 1480 / 60; w = 2 * pi * fr;
  v1 = 4e-3 * sqrt(2); v2 = 0.6e-3 * sqrt(2); bpfo = 3.5848 * fr;
  n = int(secs * fs); t0 = 0.002;
  print "time_s,acc_m_s2";
  for (i = 0; i < n; i++) {
    t = i / fs;
    while (t - t0 >= 1 / bpfo) t0 += 1 / bpfo;
    dt = t - t0; imp = dt >= 0 ? 3 * exp(-900 * dt) * sin(2 * pi * 3200 * dt) : 0;
    a = v1 * w * cos(w * t) + v2 * 2 * w * cos(2 * w * t + 0.5) + imp + 0.4 * (rand() - 0.5);
    printf "%.7f,%.6g\n", t, a;
  }
}' >"$out"
