"""SciPy peer for bench/frf_sparse.sh: the FRF of the same P x Q lattice as
bench_frf_sparse.c (m = 2 kg, k = 1e4 N/m, edges held to ground, Rayleigh
C = 0.05 M + 1e-4 K, force and response at DOF (P/3, Q/3)) by a loop over the
same frequencies (point s*STRIDE of the NF-point grid in [0.1, 5] Hz), each
building Z = K - w^2 M + i w C and solving Z x = e_in with SciPy's sparse
direct solver (SuperLU; UMFPACK only through scikit-umfpack, not a Debian
package). Routes:
  spsolve   scipy.sparse.linalg.spsolve(Z, b)        (COLAMD column ordering)
  splu      splu(Z, permc_spec="MMD_AT_PLUS_A").solve(b)  (ordering of Z + Z^T)
  splu_sym  splu as above with options SymmetricMode=True and
            diag_pivot_thresh=0.001 (diagonal pivots preferred, as UMFPACK's
            symmetric strategy does)
  auto      (default) times each route on the first frequency (CPU time, so a
            loaded machine does not decide it) and runs the loop with the fastest.

usage: /usr/bin/python3 frf_sparse_scipy.py P Q NF [--stride S] [--route R] [--h HFILE]
prints "key value" lines: route, route_<name>_cpu_s (auto), scipy_s (wall time of
the loop), scipy_cpu_s, per_freq_s, load1; with HFILE (vibra's "f re im" lines,
the same frequencies): max_rel_err = max_k |H_scipy - H_vibra| / max_k |H_vibra|
and max_pointwise_rel_err = max_k |H_scipy - H_vibra| / |H_vibra|.
"""
import argparse
import os
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

ap = argparse.ArgumentParser()
ap.add_argument("p", type=int)
ap.add_argument("q", type=int)
ap.add_argument("nf", type=int)
ap.add_argument("--stride", type=int, default=1)
ap.add_argument("--route", default="auto", choices=["auto", "spsolve", "splu", "splu_sym"])
ap.add_argument("--h")
a = ap.parse_args()
p, q, ng = a.p, a.q, a.nf
k, m, ra, rb = 1e4, 2.0, 0.05, 1e-4
print(f"load1 {os.getloadavg()[0]:.2f}")


def chain(n):
    return k * sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])


K = (sp.kron(chain(p), sp.identity(q)) + sp.kron(sp.identity(p), chain(q))).tocsc()
M = (m * sp.identity(p * q)).tocsc()
C = (ra * M + rb * K).tocsc()
i0 = (p // 3) * q + q // 3
b = np.zeros(p * q, dtype=complex)
b[i0] = 1
s = max(a.stride, 1)
freqs = 0.1 + (5.0 - 0.1) * np.arange(0, ng, s) / max(ng - 1, 1)

ROUTES = {
    "spsolve": lambda Z: sla.spsolve(Z, b),
    "splu": lambda Z: sla.splu(Z, permc_spec="MMD_AT_PLUS_A").solve(b),
    "splu_sym": lambda Z: sla.splu(Z, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.001,
                                   options={"SymmetricMode": True}).solve(b),
}


def z_of(fr):
    w = 2 * np.pi * fr
    return (K - w * w * M + 1j * w * C).tocsc()


route = a.route
if route == "auto":
    best = None
    for name, solve in ROUTES.items():
        c0 = time.process_time()
        solve(z_of(freqs[0]))
        c = time.process_time() - c0
        print(f"route_{name}_cpu_s {c:.4f}")
        if best is None or c < best[1]:
            best = (name, c)
    route = best[0]
print(f"route {route}")
solve = ROUTES[route]
h = np.empty(len(freqs), dtype=complex)
t0, c0 = time.perf_counter(), time.process_time()
for j, fr in enumerate(freqs):
    h[j] = solve(z_of(fr))[i0]
t, c = time.perf_counter() - t0, time.process_time() - c0
print(f"frequencies {len(freqs)}\nscipy_s {t:.4f}\nscipy_cpu_s {c:.4f}\nper_freq_s {t / len(freqs):.4f}")
if a.h:
    v = np.loadtxt(a.h, ndmin=2)
    hv = v[:, 1] + 1j * v[:, 2]
    assert np.allclose(v[:, 0], freqs, rtol=1e-15, atol=0), "not the same frequencies"
    d = np.abs(h - hv)
    print(f"max_rel_err {np.max(d) / np.max(np.abs(hv)):.3g}")
    print(f"max_pointwise_rel_err {np.max(d / np.abs(hv)):.3g}")
