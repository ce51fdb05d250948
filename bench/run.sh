#!/bin/sh
# Run every benchmark script in turn. Usage: sh bench/run.sh BUILD_DIR
# Each script measures vibra and its peers in the same run and prints ratios.
# BLAS runs single-threaded on both sides; OPENBLAS_CORETYPE/L2_SIZE are unset
# here only (they slow current NumPy) and never in the tests.
set -eu
BUILD=${1:-build}
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
for script in bench/*.py; do
  echo "== $script"
  env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$script" "$BUILD"
done
