#!/usr/bin/python3
"""Read a Matrix Market file with scipy.io.mmread (best of three), the peer of
vb_matrix_market_read in bench/bench_model_read.c (bench/model_read.sh).

usage: /usr/bin/python3 mmread_scipy.py FILE.mtx
Prints `mmread_s SECONDS` (wall time of the best run, the file already in the
page cache after the first) and `mmread_MB_s` (file size / time).
"""
import os
import sys
import time

import scipy.io


def main():
    path = sys.argv[1]
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        a = scipy.io.mmread(path)
        a = a.tocsc()  # the same end product: compressed columns
        best = min(best, time.perf_counter() - t0)
    size = os.path.getsize(path)
    print("mmread_rows %d" % a.shape[0])
    print("mmread_s %.4f" % best)
    print("mmread_MB_s %.1f" % (size / best / 1e6))


if __name__ == "__main__":
    main()
