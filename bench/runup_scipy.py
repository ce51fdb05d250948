#!/usr/bin/python3
"""runup_scipy.py: the SciPy peer of bench_runup.c (issue 17), the same
pipeline written the way a NumPy/SciPy user writes it: tacho edges by
vectorised level crossings with linear interpolation, the shaft angle by
scipy.interpolate.PchipInterpolator through the pulses, anti-alias
filtering by scipy.signal.sosfiltfilt (Butterworth order 8, zero phase) at
0.75 (S/2) f_min (the angle-domain Nyquist at the lowest speed, S = 128), the
angle grid's times by np.interp on the monotone angle, the filtered signal
at those times by np.interp (linear; the record is oversampled 50x at the
passband edge, so linear interpolation adds < 1e-4), and per-block Hann
rfft of 8 revolutions. Same synthetic record (formulas of bench_runup.c;
NumPy's noise). Prints the time, the 1x error against the closed form and
the peak RSS. Usage: runup_scipy.py [--minutes M]
"""
import resource
import sys
import time

import numpy as np
import scipy.interpolate as si
import scipy.signal as ss

FS, F0, F1, FN, ZETA = 51200.0, 10.0, 100.0, 50.0, 0.05
S, R = 128, 8


def sdof(f):
    q = f / FN
    d, g = 1 - q * q, 2 * ZETA * q
    return q * q / np.sqrt(d * d + g * g), np.arctan2(g, d)


def synth(T):
    n = int(T * FS)
    t = np.arange(n) / FS
    a = (F1 - F0) / T
    th = 2 * np.pi * (F0 * t + 0.5 * a * t * t)
    A, phi = sdof(F0 + a * t)
    rng = np.random.default_rng(1)
    x = (A * np.cos(th - phi) + 0.2 * np.cos(2 * th - 0.7) + 0.1 * np.cos(3 * th + 0.4)
         + 0.01 * (rng.random(n) - 0.5))
    tacho = np.where(np.mod(th, 2 * np.pi) < 0.3, 5.0, 0.0)
    return x, tacho


def track(x, tacho, orders):
    level = 0.5 * (tacho.min() + tacho.max())
    i = np.nonzero((tacho[:-1] < level) & (tacho[1:] >= level))[0]
    edges = (i + (level - tacho[i]) / (tacho[i + 1] - tacho[i])) / FS
    theta_k = 2 * np.pi * np.arange(len(edges))
    law = si.PchipInterpolator(edges, theta_k, extrapolate=False)
    f_min = np.min(np.diff(theta_k) / np.diff(edges)) / (2 * np.pi)
    sos = ss.butter(8, 0.75 * (S / 2) * f_min, fs=FS, output="sos")
    y = ss.sosfiltfilt(sos, x)
    t = np.arange(len(x)) / FS
    inside = (t >= edges[0]) & (t <= edges[-1])
    th_t = law(t[inside])
    n_blocks = int((theta_k[-1] / (2 * np.pi)) // R)
    th_grid = np.arange(n_blocks * R * S) * (2 * np.pi / S)
    t_grid = np.interp(th_grid, th_t, t[inside])
    z = np.interp(t_grid, t, y).reshape(n_blocks, R * S)
    w = ss.get_window("hann", R * S)
    X = np.fft.rfft(z * w, axis=1) * (2 / w.sum())
    t_end = np.interp(np.arange(1, n_blocks + 1) * 2 * np.pi * R, th_t, t[inside])
    t_start = t_grid[::R * S]
    rpm = 60 * R / (t_end - t_start)
    k = (np.asarray(orders) * R).astype(int)
    return rpm, np.abs(X[:, k]), -np.degrees(np.angle(X[:, k]))


def main():
    minutes = 10.0
    if "--minutes" in sys.argv:
        minutes = float(sys.argv[sys.argv.index("--minutes") + 1])
    x, tacho = synth(60 * minutes)
    t0, c0 = time.perf_counter(), time.process_time()
    rpm, amp, _ = track(x, tacho, [1, 2, 3])
    dt, dc = time.perf_counter() - t0, time.process_time() - c0
    A, _ = sdof(rpm / 60)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"scipy {dt:.4f} s ({len(x) / dt:.4g} samples/s) blocks {len(rpm)}")
    print(f"scipy cpu {dc:.4f} s")
    print(f"scipy 1x max relative amplitude error vs closed form {np.max(np.abs(amp[:, 0] / A - 1)):.3g}")
    print(f"scipy peak RSS {peak:.1f} MB, input (2 channels) {2 * x.nbytes / 1048576:.1f} MB")


if __name__ == "__main__":
    main()
