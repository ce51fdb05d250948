"""lscf_numpy.py: the LSCF pole sweep of src/ident/ema_lscf.c in NumPy, written
the straightforward vectorised way: the same model (z = exp(-i w dt),
dt = 1 / (2 * 1.25 f_max), real coefficients, numerator of the highest order,
alpha_p = I, unity weighting), the same normal equations formed from the data
matrices X (lines x (q+1)) and Y_o (lines x (p+1) n_ref) per response,
R = Re X^H X, S_o = Re X^H Y_o, T_o = Re Y_o^H Y_o, M = sum_o T_o - S_o^T R^-1 S_o
(R^-1 by numpy.linalg.eigh with the small eigenvalues dropped, as in C),
then per order the leading block solved (numpy.linalg.solve), the block
companion matrix and numpy.linalg.eig (eigenvalues and vectors, the
participation vectors being its last block rows), s = -ln(z) / dt, Im s > 0, |s| / 2 pi in the band.

usage: lscf_numpy.py DIR P_MAX
Reads DIR/frf.bin (bench_ema --dump), prints numpy_s (best of 3) and, when
DIR/poles_lib.txt and poles_true.txt exist, how far vibra's poles of the true
modes are from NumPy's, and both from the true poles, order by order.
"""
import sys
import time

import numpy as np


def read_set(path):
    a = np.fromfile(path, dtype=np.float64)
    no, ni, nf = (int(v) for v in a[:3])
    f = a[3:3 + nf]
    n = no * ni * nf
    re = a[3 + nf:3 + nf + n].reshape(ni, no, nf)
    im = a[3 + nf + n:3 + nf + 2 * n].reshape(ni, no, nf)
    return f, re + 1j * im  # H[r, o, k]


def lscf(f, H, orders):
    ni, no, nf = H.shape
    pmax = max(orders)
    q = pmax
    dt = 1.0 / (2 * 1.25 * f[-1])
    H = H / np.abs(H).max()
    X = np.exp(-1j * 2 * np.pi * f[:, None] * dt * np.arange(q + 1)[None, :])  # nf x (q+1)
    R = (X.conj().T @ X).real
    # R^-1 through its eigen-decomposition, eigenvalues below 1e-9 max dropped,
    # as ema_lscf.c does (the numerator basis is redundant on the band)
    lam, V = np.linalg.eigh(R)
    keep = lam > 1e-9 * lam.max()
    G = (V[:, keep] / np.sqrt(lam[keep])).T  # rank x (q+1)
    Xp = X[:, :pmax + 1]
    n = (pmax + 1) * ni
    M = np.zeros((n, n))
    for o in range(no):
        Ho = H[:, o, :].T  # nf x ni
        Y = -(Xp[:, :, None] * Ho[:, None, :]).reshape(nf, n)  # columns (j, r)
        S = (X.conj().T @ Y).real
        T = (Y.conj().T @ Y).real
        W = G @ S
        M += T - W.T @ W
    poles = {}
    for p in orders:
        m = p * ni
        alpha = np.linalg.solve(M[:m, :m], -M[:m, m:m + ni])  # rows (j, r), columns c
        C = np.zeros((m, m))
        C[:m - ni, ni:] = np.eye(m - ni)
        for j in range(p):
            C[m - ni:, j * ni:(j + 1) * ni] = -alpha[j * ni:(j + 1) * ni, :].T
        z, V = np.linalg.eig(C)
        s = -np.log(z) / dt
        keep = (z.imag < 0) & (s.imag > 0) & (np.abs(s) >= 2 * np.pi * f[0]) & \
            (np.abs(s) <= 2 * np.pi * f[-1])
        s = s[keep]
        part = V[m - ni:, keep]
        order = np.argsort(np.abs(s))
        poles[p] = (s[order], part[:, order])
    return poles


def compare(poles, d):
    """At every order, for each true mode: the nearest NumPy pole, the vibra pole
    nearest to that one, and both poles' distance from the true pole."""
    lib = np.loadtxt(f"{d}/poles_lib.txt", ndmin=2)
    tr = np.loadtxt(f"{d}/poles_true.txt", ndmin=2)
    t = tr[:, 0] + 1j * tr[:, 1]
    n_np = sum(s.size for s, _ in poles.values())
    print(f"poles vibra {lib.shape[0]} numpy {n_np}")
    rows = []
    for p, (s, _) in sorted(poles.items()):
        mine = lib[lib[:, 0] == p]
        sl = mine[:, 1] + 1j * mine[:, 2]
        if p < 40 or not s.size or not sl.size:
            continue  # from order 40: every mode is there, one reference or three
        near = s[np.abs(s[None, :] - t[:, None]).argmin(axis=1)]
        e_np = np.abs(near - t) / np.abs(t)
        e_lib = np.abs(sl[None, :] - t[:, None]).min(axis=1) / np.abs(t)
        diff = np.abs(sl[None, :] - near[:, None]).min(axis=1) / np.abs(near)
        rows.append((p, diff.max(), e_np.max(), e_lib.max()))
    for p, df, en, el in rows:
        if p in (40, 60, 80):
            print(f"order {p}: vibra vs numpy {df:.1e}, numpy vs true {en:.1e}, "
                  f"vibra vs true {el:.1e} (max over the modes, relative)")
    if rows:
        print(f"max_rel_diff {max(r[1] for r in rows):.3e} (vibra vs numpy, poles of the true "
              f"modes, orders {rows[0][0]}..{rows[-1][0]}); largest distance from the true "
              f"poles: numpy {max(r[2] for r in rows):.1e}, vibra {max(r[3] for r in rows):.1e}")


def main():
    d, pmax = sys.argv[1], int(sys.argv[2])
    f, H = read_set(f"{d}/frf.bin")
    orders = list(range(2, pmax + 1, 2))
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        poles = lscf(f, H, orders)
        best = min(best, time.perf_counter() - t0)
    print(f"numpy_s {best:.6f}")
    try:
        compare(poles, d)
    except OSError:
        pass


if __name__ == "__main__":
    main()
