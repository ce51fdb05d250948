"""SciPy peer for bench/modes.sh: scipy.linalg.eigh(K, M) on the same chain.

usage: /usr/bin/python3 modes_scipy.py RAW_FILE RUNS   (prints "scipy_s <best>")
RAW_FILE: first line n, then "m_i k_i" per DOF (fixed-free chain).
"""
import sys
import time

import numpy as np
import scipy.linalg

with open(sys.argv[1]) as f:
    n = int(f.readline())
    mk = np.loadtxt(f)
m, k = mk[:, 0], mk[:, 1]
K = np.zeros((n, n))
for i in range(n):
    K[i, i] = k[i] + (k[i + 1] if i + 1 < n else 0.0)
    if i + 1 < n:
        K[i, i + 1] = K[i + 1, i] = -k[i + 1]
M = np.diag(m)
best = 1e300
for _ in range(int(sys.argv[2])):
    t0 = time.perf_counter()
    w, v = scipy.linalg.eigh(K, M)
    best = min(best, time.perf_counter() - t0)
print(f"scipy_s {best:.6f}")
