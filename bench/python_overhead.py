"""The Python interface's overhead per call against the same C call.

Runs bench_python_overhead (the C loop) and the same calls through the vibra
package N times each (best of 5 runs, process CPU time), and prints µs per call,
the ratio Python/C and the overhead (Python - C) per call. The inputs are the
C program's: levels of 8 samples (little work: mostly the cost of the calls), rspec of a
400-sample record (1 damping, 5 periods, 1 thread), modes of the 3-DOF
three-storey building (assembled once), and its FRF at 8 frequencies.
Usage: python3 bench/python_overhead.py BUILD_DIR [N]
"""
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))

import numpy as np  # noqa: E402

MODEL = """name: three-storey
masses:
  - {dof: floor1, m: 2.0e5}
  - {dof: floor2, m: 2.0e5}
  - {dof: floor3, m: 1.0e5}
springs:
  - {between: [ground, floor1], k: 1.8e8}
  - {between: [floor1, floor2], k: 1.2e8}
  - {between: [floor2, floor3], k: 0.6e8}
dampers:
  - {between: [ground, floor1], c: 1.0e5}
"""


def best_us(fn, n):
    best = float("inf")
    for _ in range(5):
        t0 = time.process_time()
        for _ in range(n):
            fn()
        best = min(best, (time.process_time() - t0) / n * 1e6)
    return best


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
    os.environ.setdefault("VIBRA_LIBRARY", os.path.join(build, "libvibra.so"))
    import vibra

    out = subprocess.run([os.path.join(build, "bench_python_overhead"), str(n)],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    print(out[0])
    print("python: %s %s, numpy %s | rspec kernel: %s" % (
        platform.python_implementation(), platform.python_version(), np.__version__,
        vibra.rspec(np.ones(4), 0.01, periods_s=[1.0]).isa))
    c_us = dict((k, float(v)) for k, v in (line.split() for line in out[1:]))

    i = np.arange(400)
    rec = np.sin(0.37 * i) * np.exp(-0.01 * i)
    periods = 0.1 * np.arange(1, 6)
    freq = 0.5 + np.arange(8.0)
    model = vibra.Model.from_yaml_string(MODEL, "bench")
    model.modes()  # assemble once, as the C loop
    x8 = rec[:8].copy()
    calls = {
        "levels": lambda: vibra.levels(x8, 100.0, band_hz=(10.0, 40.0), nfft=8),
        "rspec": lambda: vibra.rspec(rec, 0.01, damping=[0.05], periods_s=periods, threads=1),
        "modes": lambda: model.modes(),
        "frf": lambda: model.frf(freq, "floor1", "floor3"),
    }
    print("%-6s %12s %12s %9s %14s" % ("call", "c_us", "python_us", "py/c", "overhead_us"))
    for name, fn in calls.items():
        p = best_us(fn, n)
        c = c_us[name]
        print("%-6s %12.3f %12.3f %9.2f %14.3f" % (name, c, p, p / c, p - c))


if __name__ == "__main__":
    main()
