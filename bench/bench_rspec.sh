#!/bin/sh
# Response-spectrum benchmark (issue 5): vibra vs SciPy/NumPy vs a plain C loop.
# Usage: sh bench/bench_rspec.sh BUILD_DIR
exec /usr/bin/python3 "$(dirname "$0")/rspec.py" "${1:-build}"
