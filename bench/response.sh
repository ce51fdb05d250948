#!/bin/sh
# Linear response (issue 4): SDOF time integration against scipy solve_ivp
# (and Octave ode45 when installed), and a 200-DOF receptance at 2000
# frequencies against NumPy/SciPy. Prints times, errors and ratios
# (ratio = peer time / vibra time, > 1 means vibra is faster).
# BLAS runs single-threaded on both sides; OPENBLAS_CORETYPE/L2_SIZE are unset
# for this command only (they slow current NumPy), never in the tests.
# usage: bench/response.sh BUILD_DIR
set -eu
B=${1:-build}
here=$(dirname "$0")
OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE \
  /usr/bin/python3 "$here/response_scipy.py" "$B"
