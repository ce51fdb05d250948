"""Shared helpers of the Python interface's tests.

The tests find the library as the package does (VIBRA_LIBRARY, else the build
tree) and the CLI through VIBRA_CLI (else build/vibra next to the sources).
"""
import json
import os
import subprocess

import pytest

try:
    import numpy as np
except ImportError:  # each test module skips itself (pytest.importorskip)
    np = None

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")


def cli_path():
    p = os.environ.get("VIBRA_CLI") or os.path.join(ROOT, "build", "vibra")
    if not os.path.exists(p):
        pytest.skip("the vibra CLI is not built (%s)" % p)
    return p


def run_cli(*args, check=True):
    """Run the vibra CLI; return (exit code, stdout, stderr)."""
    r = subprocess.run([cli_path()] + [str(a) for a in args], capture_output=True, text=True,
                       env=dict(os.environ, OMP_NUM_THREADS="1"))
    if check and r.returncode != 0:
        raise AssertionError("vibra %s failed (%d): %s" % (" ".join(map(str, args)),
                                                         r.returncode, r.stderr))
    return r.returncode, r.stdout, r.stderr


def cli_json(*args):
    return json.loads(run_cli(*args, "--format", "json")[1])


def close(got, want, rtol=1e-12, atol=0.0):
    """Elementwise |got - want| <= atol + rtol |want|, with a message naming the worst entry."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape, "shape %s, want %s" % (got.shape, want.shape)
    bad = np.abs(got - want) > atol + rtol * np.abs(want)
    if bad.any():
        i = np.argmax(np.abs(got - want) - rtol * np.abs(want))
        raise AssertionError("%d entries differ; worst at %d: got %r want %r"
                             % (bad.sum(), i, got.flat[i], want.flat[i]))
