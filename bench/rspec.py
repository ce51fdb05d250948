#!/usr/bin/python3
"""Response-spectrum benchmark: vibra against SciPy and NumPy peers, same run.

Usage: /usr/bin/python3 bench/rspec.py BUILD_DIR

Runs BUILD_DIR/bench_rspec (vibra and a plain C loop), which writes the
40 000-sample record (dt = 0.005 s) and vibra's SD for 300 periods (0.01-10 s,
log-spaced) x 5 dampings; then times on the same record and oscillators
  (a) scipy.signal.lfilter with the exact (ramp-invariant) recurrence
      coefficients, one call per oscillator, SD only (coefficients computed
      outside the timing; best of 3 per damping);
  (b) a NumPy frequency-domain solution (rfft, transfer function, irfft with
      4x zero padding), vectorised over periods, SD only;
  (c) Octave's filter() with the same coefficients (bench/rspec_octave.m),
      when octave is installed (BENCH_PKGS lists it; it is large).
Prints the CPU (bench_rspec's "cpu:" line), ns per oscillator-step, the
ratios, and the peers' largest SD difference from vibra (a check that all
compute the same thing); then, for every kernel copy the CPU runs (generic,
baseline SSE2, AVX2, AVX-512), the time with all quantities and with PSA
only against the SD-only vector loop of the same instruction set (the
limit; aims: all <= 2x, PSA only <= 1.2x) and against lfilter. One-thread
figures are process CPU time on both sides (the machine is shared).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.signal import lfilter

NP, ND, DT = 300, 5, 0.005
ZETAS = [0.005, 0.02, 0.05, 0.10, 0.20]


def coeffs(w, z, dt):
    """Exact piecewise-linear step (Chopra Table 5.2.1 per unit mass)."""
    s1 = np.sqrt(1 - z * z)
    wd = w * s1
    e, sn, cs, k = np.exp(-z * w * dt), np.sin(wd * dt), np.cos(wd * dt), w * w
    a11 = e * (z / s1 * sn + cs)
    a12 = e * sn / wd
    a21 = -e * w / s1 * sn
    a22 = e * (cs - z / s1 * sn)
    b11 = (2 * z / (w * dt) + e * (((1 - 2 * z * z) / (wd * dt) - z / s1) * sn
                                   - (1 + 2 * z / (w * dt)) * cs)) / k
    b12 = (1 - 2 * z / (w * dt) + e * ((2 * z * z - 1) / (wd * dt) * sn + 2 * z / (w * dt) * cs)) / k
    b21 = (-1 / dt + e * ((w / s1 + z / (dt * s1)) * sn + cs / dt)) / k
    b22 = (1 - e * (z / s1 * sn + cs)) / (k * dt)
    b = [-b12, -(b11 - a22 * b12 + a12 * b22), -(a12 * b21 - a22 * b11)]
    a = [1.0, -(a11 + a22), a11 * a22 - a12 * a21]
    return b, a


def sd_lfilter(ag, periods, reps=3):
    """SD by lfilter, one call per oscillator (per-oscillator coefficients
    rule out one call on a 2-D input). Timed per damping as the best of reps
    runs, summed: on the shared machine a short best-of is what vibra gets too."""
    out = np.empty((ND, NP))
    coef = [[coeffs(2 * np.pi / t, z, DT) for t in periods] for z in ZETAS]
    total = 0.0
    for d in range(ND):
        best = 1e30
        for _ in range(reps):
            t0 = time.process_time()
            for p in range(NP):
                b, a = coef[d][p]
                out[d, p] = np.max(np.abs(lfilter(b, a, ag)))
            best = min(best, time.process_time() - t0)
        total += best
    return total, out


def sd_fft(ag, periods, chunk=25):
    n = len(ag)
    nfft = 1 << int(np.ceil(np.log2(4 * n)))
    A = np.fft.rfft(ag, nfft)
    w = 2 * np.pi * np.fft.rfftfreq(nfft, DT)
    out = np.empty((ND, NP))
    for d, z in enumerate(ZETAS):
        for p0 in range(0, NP, chunk):
            wn = (2 * np.pi / periods[p0:p0 + chunk])[:, None]
            U = -A[None, :] / (wn * wn - w * w + 2j * z * wn * w)
            u = np.fft.irfft(U, nfft, axis=1)[:, :n]
            out[d, p0:p0 + chunk] = np.max(np.abs(u), axis=1)
    return out


def octave_run(octave, ag, tmp):
    """Time Octave's filter() on the same oscillators; (ns/step, SD) or None."""
    rec, out = os.path.join(tmp, "oct_record.txt"), os.path.join(tmp, "oct_sd.txt")
    np.savetxt(rec, ag, fmt="%.17g")
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "rspec_octave.m")
    subprocess.run([octave, "--no-gui", "--quiet", script, rec, out], check=True,
                   capture_output=True)
    v = np.loadtxt(out)
    return v[0], v[1:].reshape(ND, NP)


def best_of(f, reps):
    best = 1e30
    for _ in range(reps):
        t0 = time.process_time()
        r = f()
        best = min(best, time.process_time() - t0)
    return best, r


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    tmp = tempfile.mkdtemp(prefix="vibra-bench-")
    try:
        env = dict(os.environ, OMP_NUM_THREADS="2")
        txt = subprocess.run([os.path.join(build, "bench_rspec"), tmp], check=True,
                             capture_output=True, text=True, env=env).stdout
        ag = np.loadtxt(os.path.join(tmp, "record.txt"))
        sd_vibra = np.loadtxt(os.path.join(tmp, "sd.txt")).reshape(ND, NP)
        octave = shutil.which("octave")
        oct_res = octave_run(octave, ag, tmp) if octave else None
    finally:
        shutil.rmtree(tmp)
    ns = {m.group(1): float(m.group(2))
          for m in re.finditer(r"^(\S+) ([0-9.]+) ns/osc-step", txt, re.M)}
    periods = np.exp(np.linspace(np.log(0.01), np.log(10), NP))
    periods[-1] = 10.0
    steps = NP * ND * (len(ag) - 1)
    t_lf, sd_lf = sd_lfilter(ag, periods)
    t_ff, sd_ff = best_of(lambda: sd_fft(ag, periods), 1)
    ns["scipy-lfilter"] = 1e9 * t_lf / steps
    ns["numpy-fft"] = 1e9 * t_ff / steps
    err_lf = np.max(np.abs(sd_lf / sd_vibra - 1))
    # The FFT method is band-limited, the recurrence piecewise-linear: they
    # agree only where the oscillator is well resolved (T >= 10 dt).
    ok = periods >= 10 * DT
    err_ff = np.max(np.abs(sd_ff[:, ok] / sd_vibra[:, ok] - 1))
    for line in txt.splitlines():
        if line.startswith("cpu:") or line.startswith("default kernel copy:"):
            print(line)
        if "DIFFERENT" in line or line.startswith("limit-") and "differs" in line:
            print("WARNING: " + line)
    print("response spectra: 40000 samples, dt 0.005 s, 300 periods 0.01-10 s, 5 dampings")
    print("%-14s %12s  %s" % ("method", "ns/osc-step", "note"))
    notes = {"vibra": "1 thread, no interpolation (same work as the peers), SD+SV+SA+times",
             "vibra-interp": "1 thread, band-limited interpolation where dt > T/10",
             "vibra-2t": "2 threads, no interpolation (wall time: on a shared machine, noisy)",
             "c-loop": "plain scalar C loop, one oscillator at a time, same peaks and times",
             "scipy-lfilter": "SD only; max |SD/vibra - 1| = %.2e" % err_lf,
             "numpy-fft": "SD only, 4x zero padding; max |SD/vibra - 1| (T >= 10 dt) = %.2e" % err_ff}
    for k in ["vibra", "vibra-interp", "vibra-2t", "c-loop", "scipy-lfilter", "numpy-fft"]:
        print("%-14s %12.4f  %s" % (k, ns[k], notes[k]))
    if oct_res is None:
        print("octave         not installed (add octave to BENCH_PKGS)")
    else:
        ns["octave"] = 1e9 * oct_res[0] / steps
        print("%-14s %12.4f  %s" % ("octave", ns["octave"],
              "filter(), SD only; max |SD/vibra - 1| = %.2e"
              % np.max(np.abs(oct_res[1] / sd_vibra - 1))))
        print("ratio octave / vibra (1 thread): %.1fx" % (ns["octave"] / ns["vibra"]))
    best_py = min(ns["scipy-lfilter"], ns["numpy-fft"])
    print("ratio best SciPy/NumPy method / vibra (1 thread): %.1fx (aim: >= 50x)"
          % (best_py / ns["vibra"]))
    print("ratio vibra (1 thread) / plain C loop: %.2f (below 1: faster than the scalar limit)"
          % (ns["vibra"] / ns["c-loop"]))
    lf = ns["scipy-lfilter"]
    print()
    print("kernel copies, 1 thread, ns/osc-step; limit = SD-only vector loop, same ISA and width")
    print("%-9s %8s %8s %8s  %9s %9s  %11s %11s" % ("copy", "all", "psa", "limit", "all/limit",
                                                   "psa/limit", "lfilter/all", "lfilter/psa"))
    for isa in ["generic", "baseline", "avx2", "avx512"]:
        if "vibra-" + isa not in ns:
            print("%-9s not run (this CPU cannot)" % isa)
            continue
        a, p, l = ns["vibra-" + isa], ns["vibra-%s-psa" % isa], ns["limit-" + isa]
        print("%-9s %8.4f %8.4f %8.4f  %9.2f %9.2f  %11.1f %11.1f" % (isa, a, p, l, a / l, p / l,
                                                                       lf / a, lf / p))
    print("aims: all/limit <= 2, psa/limit <= 1.2; identical bits across copies: %s"
          % ("no (see WARNING)" if "DIFFERENT" in txt else "yes"))


if __name__ == "__main__":
    main()
