"""SciPy peer for bench/modes_sparse.sh: the lowest 10 modes of the same
P x Q lattice (masses m = 2 kg, springs k = 1e4 N/m, edges held to ground) by
scipy.sparse.linalg.eigsh(K, 10, M, sigma, which='LM') in shift-invert mode,
with vibra's ncv (30), ARPACK tolerance (1e-12) and start vector (v0: vibra's fixed
pseudo-random vector through OP, made before the clock starts), so the three do the
same iterations.

usage: /usr/bin/python3 modes_sparse_scipy.py P Q SIGMA RUNS
prints "scipy_s <best>", "solve_cpu_s <its processor time>", "max_rel_err <vs closed form>", "rss_before_bytes <resident
before eigsh>", "maxrss_bytes <peak>".
"""
import resource
import sys
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

p, q, sigma, runs = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
k, m = 1e4, 2.0


def chain(n):
    """k * tridiag(-1, 2, -1): a fixed-fixed chain of n DOFs."""
    return k * sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])


# DOF (i, j) is i*q + j, as in bench_modes_sparse.c
K = (sp.kron(chain(p), sp.identity(q)) + sp.kron(sp.identity(p), chain(q))).tocsc()
M = (m * sp.identity(p * q)).tocsc()
with open("/proc/self/statm") as f:
    rss0 = int(f.read().split()[1]) * resource.getpagesize()


def start_vector(n):
    """vibra's start before OP (src/modal/modes_sparse.c): xorshift64*, uniform in [-1, 1)."""
    r, s, mask = np.empty(n), 0x9E3779B97F4A7C15, (1 << 64) - 1
    for i in range(n):
        s ^= s >> 12
        s ^= (s << 25) & mask
        s ^= s >> 27
        r[i] = (((s * 2685821657736338717) & mask) >> 11) * 2.0**-52 - 1.0
    return r


v0 = sla.splu((K - sigma * M).tocsc()).solve(M @ start_vector(p * q))  # OP r, as vibra
best, best_cpu = 1e300, 0.0
for _ in range(runs):
    t0, c0 = time.perf_counter(), time.process_time()
    w, v = sla.eigsh(K, 10, M, sigma=sigma, which="LM", ncv=30, tol=1e-12, v0=v0)
    t, c = time.perf_counter() - t0, time.process_time() - c0
    if t < best:
        best, best_cpu = t, c
i = np.arange(1, p + 1)[:, None]
j = np.arange(1, q + 1)[None, :]
exact = np.sort((k / m * 4 * (np.sin(i * np.pi / (2 * (p + 1))) ** 2
                              + np.sin(j * np.pi / (2 * (q + 1))) ** 2)).ravel())[:10]
err = np.max(np.abs(np.sqrt(np.sort(w)) - np.sqrt(exact)) / np.sqrt(exact))
print(f"scipy_s {best:.6f}")
print(f"solve_cpu_s {best_cpu:.6f}")
print(f"max_rel_err {err:.3g}")
print(f"rss_before_bytes {rss0}")
print(f"maxrss_bytes {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}")
