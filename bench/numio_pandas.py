"""numio_pandas.py: the peers of vibra's CSV reader on the same file (bench/numio.sh).

Usage: numio_pandas.py FILE [--loadtxt]. Prints "pandas_read_csv SECONDS" (best of 3,
process CPU seconds and wall seconds) and, with --loadtxt, numpy.loadtxt the same way
(one run: it is slow). The values are checked against each other.
"""
import sys
import time

import numpy as np
import pandas as pd


def best_of(fn, runs):
    cpu, wall, out = 1e30, 1e30, None
    for _ in range(runs):
        c0, w0 = time.process_time(), time.perf_counter()
        out = fn()
        cpu = min(cpu, time.process_time() - c0)
        wall = min(wall, time.perf_counter() - w0)
    return cpu, wall, out


def main():
    path = sys.argv[1]
    cpu, wall, df = best_of(lambda: pd.read_csv(path), 3)
    x = df.iloc[:, 0].to_numpy()
    print(f"pandas_read_csv {cpu:.4f} cpu_s {wall:.4f} wall_s ({len(x)} samples, sum {x.sum():.6g})")
    if "--loadtxt" in sys.argv:
        cpu, wall, y = best_of(lambda: np.loadtxt(path, skiprows=1), 1)
        assert np.array_equal(x, y)
        print(f"numpy_loadtxt {cpu:.4f} cpu_s {wall:.4f} wall_s")


if __name__ == "__main__":
    main()
