"""SciPy peer for bench/frf_sparse.sh: the FRF of the same P x Q lattice as
bench_frf_sparse.c (m = 2 kg, k = 1e4 N/m, edges held to ground, Rayleigh
C = 0.05 M + 1e-4 K, force and response at DOF (P/3, Q/3)) by a loop of
scipy.sparse.linalg.spsolve((K - w^2 M + i w C).tocsc(), f) (SuperLU unless
scikit-umfpack is installed), over the same NF frequencies in [0.1, 5] Hz.

usage: /usr/bin/python3 frf_sparse_scipy.py P Q NF [HFILE [NF_GRID]]
(NF_GRID: the first NF points of the NF_GRID-point grid vibra used; default NF)
prints "scipy_s <time>", and with HFILE (vibra's "f re im" lines)
"max_rel_err <max |H_scipy - H_vibra| / max |H_vibra|>".
"""
import sys
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

p, q, nf = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
k, m, ra, rb = 1e4, 2.0, 0.05, 1e-4


def chain(n):
    return k * sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])


K = (sp.kron(chain(p), sp.identity(q)) + sp.kron(sp.identity(p), chain(q))).tocsc()
M = (m * sp.identity(p * q)).tocsc()
C = ra * M + rb * K
i0 = (p // 3) * q + q // 3
f = np.zeros(p * q, dtype=complex)
f[i0] = 1
ng = int(sys.argv[5]) if len(sys.argv) > 5 else nf
freqs = 0.1 + (5.0 - 0.1) * np.arange(nf) / max(ng - 1, 1)
h = np.empty(nf, dtype=complex)
t0 = time.perf_counter()
for j, fr in enumerate(freqs):
    w = 2 * np.pi * fr
    x = sla.spsolve((K - w * w * M + 1j * w * C).tocsc(), f)
    h[j] = x[i0]
print(f"scipy_s {time.perf_counter() - t0:.4f}")
if len(sys.argv) > 4:
    v = np.loadtxt(sys.argv[4])
    hv = v[:, 1] + 1j * v[:, 2]
    print(f"max_rel_err {np.max(np.abs(h - hv)) / np.max(np.abs(hv)):.3g}")
