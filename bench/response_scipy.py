#!/usr/bin/python3
"""Linear-response benchmarks: vibra against SciPy, measured in the same run.

Usage: /usr/bin/python3 bench/response_scipy.py BUILD_DIR (bench/response.sh runs it)

(a) SDOF m = 1 kg, k = (2 pi)^2 N/m, zeta = 0.05, F = sin(2 pi 0.9 t) from rest,
    0..1000 s, samples every 0.01 s: vibra exact / Newmark / RK45 against
    scipy.integrate.solve_ivp(method="RK45", rtol=1e-6). Each line gives the
    wall time, the max |x - x_closed_form| and the time ratio scipy/vibra.
(b) receptance x1 -> x200 of a 200-DOF damped chain at 2000 frequencies: vibra
    direct (banded LU) and modal against NumPy's batched dense solve and a
    vectorised modal sum (scipy.linalg.eigh), and SciPy's banded solver in a loop.
Octave's ode45 is compared when `octave` is on PATH (BENCH_PKGS lists it as optional).
Both sides run single-threaded BLAS.
"""
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import scipy.integrate
import scipy.linalg

M, K, ZETA, FHZ, T_END, DT = 1.0, (2 * np.pi) ** 2, 0.05, 0.9, 1000.0, 0.01
C = 2 * ZETA * np.sqrt(K * M)


def closed_form(t):
    """x(t) from rest: steady state plus the free response cancelling it at t = 0."""
    w = 2 * np.pi * FHZ
    X = 1.0 / (K - M * w * w + 1j * C * w)
    xp0, vp0 = X.imag, (1j * w * X).imag
    wn = np.sqrt(K / M)
    wd = wn * np.sqrt(1 - ZETA ** 2)
    s = ZETA * wn
    x0, v0 = -xp0, -vp0
    xh = np.exp(-s * t) * (x0 * np.cos(wd * t) + (v0 + s * x0) / wd * np.sin(wd * t))
    return (X * np.exp(1j * w * t)).imag + xh


def run_vibra(build, case):
    out = subprocess.run([os.path.join(build, "bench_response"), case], check=True,
                         capture_output=True, text=True).stdout
    res = {}
    for line in out.split("\n"):
        if line.startswith("cpu:"):
            if case == "sdof":
                print(line)
        elif line.strip():
            name, sec, val = line.split()
            res[name] = (float(sec), float(val))
    return res


def best_of(fn, repeat=3):
    best, val = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        val = fn()
        best = min(best, time.perf_counter() - t0)
    return best, val


def scipy_sdof():
    t_eval = np.linspace(0, T_END, int(round(T_END / DT)) + 1)
    w = 2 * np.pi * FHZ

    def f(t, y):
        return [y[1], (np.sin(w * t) - C * y[1] - K * y[0]) / M]

    sol = scipy.integrate.solve_ivp(f, (0, T_END), [0.0, 0.0], method="RK45", rtol=1e-6,
                                    t_eval=t_eval)
    return np.max(np.abs(sol.y[0] - closed_form(t_eval)))


def octave_sdof():
    if not shutil.which("octave"):
        return None
    script = ("w=2*pi*0.9; k=(2*pi)^2; c=2*0.05*sqrt(k); f=@(t,y)[y(2); sin(w*t)-c*y(2)-k*y(1)];"
              "o=odeset('RelTol',1e-6); tic; [t,y]=ode45(f,0:0.01:1000,[0;0],o); printf('%g\\n',toc);")
    out = subprocess.run(["octave", "--no-gui", "--quiet", "--eval", script], check=True,
                         capture_output=True, text=True).stdout
    return float(out.strip().split()[-1])


def chain(n=200):
    k, c = 1e4, 2.0
    Kc = np.zeros((n, n))
    Cc = np.zeros((n, n))
    for i in range(n):
        for A, v in ((Kc, k), (Cc, c)):
            A[i, i] += v
            if i > 0:
                A[i - 1, i - 1] += v
                A[i - 1, i] -= v
                A[i, i - 1] -= v
    return np.eye(n), Cc, Kc


def frf_grid():
    return 2 * np.pi * np.linspace(0.01, 40.0, 2000)


def scipy_direct(Mc, Cc, Kc):
    w = frf_grid()
    n = Kc.shape[0]
    b = np.zeros(n, complex)
    b[0] = 1
    h = np.empty(w.size, complex)
    for s in range(0, w.size, 250):  # batches keep the stacked matrices in memory
        ws = w[s:s + 250, None, None]
        Z = Kc[None] + 1j * ws * Cc[None] - ws ** 2 * Mc[None]
        h[s:s + 250] = np.linalg.solve(Z, np.broadcast_to(b, (ws.shape[0], n))[..., None])[:, -1, 0]
    return np.sum(np.abs(h))


def scipy_modal(Mc, Cc, Kc):
    w = frf_grid()
    lam, phi = scipy.linalg.eigh(Kc, Mc)
    cr = np.einsum("ir,ij,jr->r", phi, Cc, phi)
    num = phi[-1] * phi[0]
    h = (num[None] / (lam[None] - w[:, None] ** 2 + 1j * w[:, None] * cr[None])).sum(axis=1)
    return np.sum(np.abs(h))


def scipy_banded(Mc, Cc, Kc):
    w = frf_grid()
    n = Kc.shape[0]
    b = np.zeros(n, complex)
    b[0] = 1
    h = np.empty(w.size, complex)
    for i, wi in enumerate(w):
        Z = Kc + 1j * wi * Cc - wi ** 2 * Mc
        ab = np.zeros((3, n), complex)
        ab[0, 1:] = np.diag(Z, 1)
        ab[1] = np.diag(Z)
        ab[2, :-1] = np.diag(Z, -1)
        h[i] = scipy.linalg.solve_banded((1, 1), ab, b)[-1]
    return np.sum(np.abs(h))


def line(name, sec, extra, peer=None):
    ratio = "" if peer is None else f"  ratio {peer / sec:8.1f}x"
    print(f"  {name:34s} {sec * 1e3:10.2f} ms  {extra}{ratio}")


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    print("(a) SDOF, harmonic force, 0..1000 s, 100001 samples")
    v = run_vibra(build, "sdof")
    tsp, esp = best_of(scipy_sdof, 2)
    line("scipy solve_ivp RK45 rtol 1e-6", tsp, f"max err {esp:.2e}")
    toc = octave_sdof()
    if toc is None:
        print("  octave ode45                        not installed (apt-get install octave)")
    else:
        line("octave ode45 RelTol 1e-6", toc, "")
    for name, (sec, err) in v.items():
        line("vibra " + name, sec, f"max err {err:.2e}", tsp)
        if toc is not None:
            print(f"  {'':34s} {'':13s}  vs octave ratio {toc / sec:8.1f}x")
    print("(b) receptance of a 200-DOF damped chain at 2000 frequencies")
    v = run_vibra(build, "frf")
    Mc, Cc, Kc = chain()
    td, sd = best_of(lambda: scipy_direct(Mc, Cc, Kc), 1)
    tm, sm = best_of(lambda: scipy_modal(Mc, Cc, Kc), 3)
    tb, sb = best_of(lambda: scipy_banded(Mc, Cc, Kc), 1)
    line("numpy batched dense solve", td, f"sum|H| {sd:.12g}")
    line("scipy solve_banded loop", tb, f"sum|H| {sb:.12g}")
    line("numpy/scipy vectorised modal", tm, f"sum|H| {sm:.12g}")
    sec, val = v["frf200_direct"]
    line("vibra direct", sec, f"sum|H| {val:.12g}", td)
    print(f"  {'':34s} {'':13s}  vs scipy banded ratio {tb / sec:8.1f}x")
    sec, val = v["frf200_modal"]
    line("vibra modal", sec, f"sum|H| {val:.12g}", tm)


if __name__ == "__main__":
    main()
