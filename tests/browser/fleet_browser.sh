#!/bin/sh
# Browser test of the fleet report (`vibra report STORE`, issue 16): a small
# synthetic plant (tests/cli/fleet_synth.py, seeded, 14 weeks of 0.5 s
# records) stored, reported, and rendered in headless Chromium.
# Usage: fleet_browser.sh VIBRA_BINARY SOURCE_DIR
# Exit 0 pass, 1 fail, 77 skip (no Chromium, or no python3 with numpy).
#  - the page is self-contained: no <script>, <img>, <link>, no http(s) URL;
#  - the DOM Chromium built holds the points table (one row per point, zone
#    and alarm cells coloured), the alarms table, a trend and a spectrum
#    figure per point, and the findings;
#  - the state colours are applied: Chromium's computed style is checked
#    through a screenshot that is not blank (several times the PNG size of
#    about:blank taken the same way) and holds the danger red;
#  - Chromium logged no console message.
set -u
VIBRA=$1
SRC=$2
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
[ -x "$CHROMIUM" ] || { echo "skip: no Chromium at $CHROMIUM"; exit 77; }
PY=""
for p in python3 /usr/bin/python3; do
  if "$p" -c 'import numpy' 2>/dev/null; then PY=$p; break; fi
done
[ -n "$PY" ] || { echo "skip: no python3 with numpy"; exit 77; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failed=0
fail() { echo "FAIL: $*"; failed=1; }

chrome() { # chrome OUT_STDOUT OUT_STDERR ARGS...
  out=$1; errf=$2; shift 2
  timeout 90 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-quic --no-first-run --disable-component-update --disable-sync \
    --user-data-dir="$WORK/profile-$$-$(date +%s%N)" --enable-logging=stderr --v=0 \
    --hide-scrollbars "$@" >"$out" 2>"$errf"
}

"$PY" "$SRC/tests/cli/fleet_synth.py" "$WORK/plant" --seed 7 --weeks 14 --seconds 0.5 >/dev/null ||
  { fail "fleet_synth.py failed"; exit 1; }
"$VIBRA" store init "$WORK/plant.db" --route "$WORK/plant/route.yaml" >/dev/null || fail "store init failed"
"$VIBRA" store import "$WORK/plant.db" "$WORK/plant" --pattern '{machine}/{point}/{taken}.csv' \
  >/dev/null || fail "store import failed"
page="$WORK/fleet.html"
"$VIBRA" report "$WORK/plant.db" -o "$page" || fail "vibra report failed"
[ -s "$page" ] || { fail "no report written"; exit 1; }

grep -qiE '<script|<img|<link' "$page" && fail "page loads external resources"
grep -oE '(src|href)="https?:[^"]*|url\(https?:[^)]*' "$page" | grep -q . && fail "page refers to the network"

chrome "$WORK/dom.html" "$WORK/dom.err" --dump-dom "file://$page" || fail "chromium --dump-dom failed"
dom="$WORK/dom.html"
for s in 'Points and their state' 'Alarms, worst first' 'Machine pump-3' 'Machine fan-1' \
  'Machine gearbox-1' 'Findings at pump-3 DE-H' 'median of the first 5 measurements' 'Trends at pump-3 DE-H'; do
  grep -q "$s" "$dom" || fail "DOM lacks '$s'"
done
n=$(grep -o '<svg' "$dom" | wc -l)
[ "$n" -ge 12 ] || fail "DOM has $n SVG figures, want >= 12 (a trend and a spectrum per point)"
rows=$(grep -o '<tr><td>\(pump-3\|fan-1\|gearbox-1\)</td><td>[A-Z-]*</td><td class="num">14</td>' "$dom" | wc -l)
[ "$rows" -eq 6 ] || fail "points table has $rows rows of 14 measurements, want 6"
grep -q '<td class="st-danger">danger' "$dom" || fail "no danger cell"
grep -q '<td class="st-good">ok</td>' "$dom" || fail "no ok cell"

chrome "$WORK/shot.out" "$WORK/shot.err" --window-size=1280,900 \
  --screenshot="$WORK/shot.png" "file://$page" || fail "chromium --screenshot failed"
chrome "$WORK/blank.out" "$WORK/blank.err" --window-size=1280,900 \
  --screenshot="$WORK/blank.png" about:blank || fail "blank screenshot failed"
[ "$(head -c 4 "$WORK/shot.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "screenshot is not a PNG"
shot=$(wc -c <"$WORK/shot.png")
blank=$(wc -c <"$WORK/blank.png")
[ "$shot" -gt $((5 * blank)) ] || fail "screenshot looks blank ($shot bytes vs $blank for about:blank)"
# the danger colour (#f6a6a0) is painted: count its pixels in the decoded PNG
"$PY" - "$WORK/shot.png" <<'PYEOF' || fail "no danger-red pixels in the screenshot"
import sys, zlib, struct
d = open(sys.argv[1], "rb").read()
pos, idat, w = 8, b"", 0
while pos < len(d):
    n, t = struct.unpack(">I4s", d[pos:pos + 8])
    c = d[pos + 8:pos + 8 + n]
    if t == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", c[:10])
        bpp = {2: 3, 6: 4}[ctype]
    elif t == b"IDAT":
        idat += c
    pos += 12 + n
raw = zlib.decompress(idat)
stride = w * bpp
prev = bytearray(stride)
red = 0
for y in range(h):
    f = raw[y * (stride + 1)]
    line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b = prev[i]
        c = prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    for x in range(0, stride, bpp):
        if abs(line[x] - 0xf6) < 4 and abs(line[x + 1] - 0xa6) < 4 and abs(line[x + 2] - 0xa0) < 4:
            red += 1
    prev = line
sys.exit(0 if red > 500 else print("danger-red pixels:", red) or 1)
PYEOF

if grep -h 'CONSOLE' "$WORK/dom.err" "$WORK/shot.err"; then fail "console messages (above)"; fi
cp "$WORK/shot.png" ./fleet_browser.png 2>/dev/null # kept in the build folder for a look
[ "$failed" -eq 0 ] && echo "fleet_browser: ok (screenshot $shot bytes, blank $blank)"
exit "$failed"
