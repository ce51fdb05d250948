#!/usr/bin/env python3
"""batch_rspec_scipy.py: the Python peer of bench/bench_batch.sh.

Response spectra (SD and PSA, 5 % damping) of every record listed in a
manifest, in one Python loop over records and periods, by the fastest SciPy
route we know for exact spectra: the SDOF relative-displacement transfer
function H(s) = -1 / (s^2 + 2 zeta w s + w^2) discretised with a first-order
hold (scipy.signal.cont2discrete(..., method="foh")), which is exact for an
excitation linear between samples -- the same assumption as the
Nigam-Jennings recurrence vibra uses -- and run with scipy.signal.lfilter
(C code) over the record; the coefficients are computed once per (dt, period)
and reused. SD = max |u|, PSA = w^2 SD. Periods are at least 10 dt, so vibra
does not resample the record and the two compute the same numbers.

usage: batch_rspec_scipy.py MANIFEST.csv PERIODS_FIRST PERIODS_LAST N [CHECK.json]
Prints one line "seconds S cpu C records R read_seconds RS read_cpu RC": the wall and
CPU time of the compute loop (records already in memory), and of reading the records
with pandas.read_csv (the fastest CSV reader in Python's stack; numpy.loadtxt is
several times slower), so that the whole job a user would run is RS + S. With
CHECK.json writes {id: psa list} of the first 20 records for the comparison.
"""
import csv
import json
import os
import sys
import time

import numpy as np
import pandas as pd
from scipy import signal


def read_record(path):
    data = pd.read_csv(path, engine="c", dtype=np.float64).to_numpy()
    return data[1, 0] - data[0, 0], np.ascontiguousarray(data[:, 1])


def main():
    manifest, first, last, n = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
    check = sys.argv[5] if len(sys.argv) > 5 else None
    periods = np.geomspace(first, last, n)
    zeta = 0.05
    base = os.path.dirname(manifest)
    tasks = list(csv.DictReader(open(manifest, newline="")))
    r0, rc0 = time.perf_counter(), time.process_time()
    records = [(t["id"], read_record(os.path.join(base, t["input"]))) for t in tasks]
    read_s, read_cpu = time.perf_counter() - r0, time.process_time() - rc0
    coeffs = {}
    out = {}
    t0, c0 = time.perf_counter(), time.process_time()
    for rid, (dt, acc) in records:
        key = round(dt, 12)
        if key not in coeffs:
            cs = []
            for T in periods:
                w = 2 * np.pi / T
                b, a, _ = signal.cont2discrete(([-1.0], [1.0, 2 * zeta * w, w * w]), dt, method="foh")
                cs.append((np.ravel(b), a, w * w))
            coeffs[key] = cs
        psa = np.empty(n)
        for i, (b, a, w2) in enumerate(coeffs[key]):
            psa[i] = w2 * np.max(np.abs(signal.lfilter(b, a, acc)))
        out[rid] = psa
    seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
    print(f"seconds {seconds:.3f} cpu {cpu:.3f} records {len(records)} "
          f"read_seconds {read_s:.3f} read_cpu {read_cpu:.3f}")
    if check:
        ids = [t["id"] for t in tasks[:20]]
        json.dump({i: out[i].tolist() for i in ids}, open(check, "w"))


if __name__ == "__main__":
    main()
