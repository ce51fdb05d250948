#!/bin/sh
# welch.sh: Welch PSD of 10 000 000 samples (fs 51.2 kHz, nfft 8192, Hann,
# 50 % overlap): vibra vs a plain FFTW loop (the limit) vs scipy.signal.welch,
# all measured in this run. Usage: sh bench/welch.sh BUILD_DIR
# SciPy comes from Debian's /usr/bin/python3 (python3-scipy); Octave's pwelch
# from octave + octave-signal (BENCH_PKGS), skipped when they are absent.
set -eu
build=${1:-build}
out=$("$build/bench_welch" --repeat 3)
echo "$out"
tv=$(echo "$out" | awk '$1 == "vibra" { print $2 }')
tf=$(echo "$out" | awk '$1 == "fftw_loop" { print $2 }')
ts=$(/usr/bin/python3 - <<'PY'
import time, numpy as np, scipy.signal as ss
rng = np.random.default_rng(1)
x = rng.random(10_000_000) - 0.5 + np.sin(2 * np.pi * 1000 * np.arange(10_000_000) / 51200.0)
best = 1e30
for _ in range(3):
    t0 = time.perf_counter()
    ss.welch(x, fs=51200.0, window="hann", nperseg=8192, noverlap=4096)
    best = min(best, time.perf_counter() - t0)
print(best)
PY
)
echo "scipy_welch $ts $(awk -v t="$ts" 'BEGIN { printf "%.4g", 1e7 / t }')"
to=""
if command -v octave >/dev/null 2>&1; then
  to=$(octave -q --no-gui --eval 'pkg load signal; x = rand(1e7,1) - 0.5;
    w = 0.5 - 0.5*cos(2*pi*(0:8191)'"'"'/8192); best = 1e30;
    for r = 1:2, tic; [p, f] = pwelch(x, w, 0.5, 8192, 51200); best = min(best, toc); end;
    printf("%.6f\n", best)' 2>/dev/null | grep -E '^[0-9.]+$' | head -1 || true)
fi
if [ -n "$to" ]; then
  echo "octave_pwelch $to $(awk -v t="$to" 'BEGIN { printf "%.4g", 1e7 / t }')"
else
  echo "octave_pwelch not measured (needs octave and octave-signal: BENCH_PKGS)"
fi
awk -v v="$tv" -v f="$tf" -v s="$ts" 'BEGIN {
  printf "ratio vibra/fftw_loop time %.3f (aim <= 1.5)\n", v / f;
  printf "ratio scipy/vibra time %.3f (vibra %.2fx faster than SciPy)\n", s / v, s / v }'
if [ -n "$to" ]; then awk -v v="$tv" -v o="$to" 'BEGIN { printf "ratio octave/vibra time %.3f\n", o / v }'; fi
