#!/bin/sh
# Regenerate the pictures of docs/plots.md and docs/report.md.
# Usage: sh docs/gen-plots.sh [BUILD_DIR]   (default build; run `make build` first)
# Writes docs/img/plot-*.png (examples/plot_gallery.c: one figure per plot kind),
# docs/img/plot-modes-cli.png (the CLI's `modes --plot`), and, when Chromium is
# installed, docs/img/report.png (a screenshot of `vibra report`).
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}
OUT=$ROOT/docs/img
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"
cd "$ROOT" # relative model paths, as a user would type them
"$BUILD/plot_gallery" "$TMP" png examples/three-storey.yaml >/dev/null
for f in "$TMP"/*.png; do cp "$f" "$OUT/plot-$(basename "$f")"; done
"$BUILD/vibra" modes examples/torsional-three-rotor.yaml --plot "$OUT/plot-modes-cli.png" \
  >/dev/null
if [ -x /usr/bin/chromium ]; then
  "$BUILD/vibra" report examples/three-storey.yaml --spectrum examples/design-spectrum.csv \
    -o "$TMP/report.html"
  timeout 90 /usr/bin/chromium --headless --no-sandbox --disable-gpu \
    --disable-background-networking --disable-quic --no-first-run --disable-component-update \
    --disable-sync --user-data-dir="$TMP/profile" --hide-scrollbars --window-size=1100,6200 \
    --screenshot="$OUT/report.png" "file://$TMP/report.html" >/dev/null 2>&1
fi
ls "$OUT"
