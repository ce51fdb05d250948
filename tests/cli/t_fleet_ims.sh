# A real bearing record through the store (issue 16): bearing 3, x channel
# (column 5) of the first file of NASA/IMS test 1 (../shared/refdata/ims/,
# 20 kHz, in g; Rexnord ZA-2115: 16 rollers, d 0.331 in, D 2.815 in, contact
# angle 15.17 deg, 2000 rpm) stored with `vibra store add`, and the stored
# quantities checked against `vibra levels` and `vibra analyze` on the same
# channel. The folder holds one healthy snapshot of the run, so no rise
# before failure can be shown here: that needs the later files of the run.
# Skipped (a case that says so) when the folder is absent.
IMS=${VIBRA_REFDATA:-$SRC/../shared/refdata}/ims/IMS_1st_test_2003.10.22.12.06.24.txt
PY=""
for p in python3 /usr/bin/python3; do
  if "$p" -c 'import sqlite3' 2>/dev/null; then PY=$p; break; fi
done

if [ ! -f "$IMS" ]; then
  case_begin "IMS record absent: skipped ($IMS)"
else
  case_begin "the IMS snapshot stored through the route, its quantities as levels and analyze give them"
  # a time column, so that the reader knows fs = 20 kHz; the unit from the name (acc_g)
  awk 'BEGIN { print "time_s,acc_g" } { printf "%.8f,%s\n", (NR - 1) / 20000, $5 }' "$IMS" \
    >"$WORK/b3x.csv"
  write_file route.yaml <<'EOF'
machines:
  - name: ims-rig
    type: IMS run-to-failure rig, test 1
    rpm: 2000
    bearings:
      B3: {geometry: {n: 16, d: 0.331, D: 2.815, angle: 15.17}}
    points:
      - {name: B3-X, bearing: B3, direction: radial, units: g, sensitivity: 1.0}
EOF
  run store init "$WORK/ims.db" --route "$WORK/route.yaml"
  expect_status 0
  run store add "$WORK/ims.db" "$WORK/b3x.csv" --machine ims-rig --point B3-X \
    --taken 2003-10-22T12-06-24
  expect_status 0
  run levels "$WORK/b3x.csv" --format json
  expect_status 0
  cp "$WORK/stdout" "$WORK/levels.json"
  run analyze "$WORK/b3x.csv" --rpm 2000 --bearing-geometry n=16,d=0.331,D=2.815,angle=15.17 \
    --format json
  expect_status 0
  cp "$WORK/stdout" "$WORK/analyze.json"
  "$PY" - "$WORK/ims.db" "$WORK/levels.json" "$WORK/analyze.json" <<'EOF' || fail "stored values differ"
import json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
lv = json.load(open(sys.argv[2]))
an = json.load(open(sys.argv[3]))
got = dict(db.execute("SELECT quantity, value FROM value"))
taken = db.execute("SELECT taken, fs_hz, n_samples FROM measurement").fetchall()
g = 9.80665
line = lambda lines, label: next(l["amplitude"] for l in lines if l["label"] == label)
want = {
    "velocity_rms": lv["velocity_rms_mm_s"],
    "accel_rms": lv["rms"] * g,
    "accel_peak": lv["peak"] * g,
    "crest": lv["crest_factor"],
    "kurtosis": lv["kurtosis"],
    "order_1x": line(an["lines"], "1x"),
    "order_2x": line(an["lines"], "2x"),
    "envelope_bpfo": line(an["envelope"]["lines"], "BPFO"),
    "envelope_bpfi": line(an["envelope"]["lines"], "BPFI"),
}
bad = 0
if taken != [("2003-10-22T12:06:24", 20000.0, 20480)]:
    print("measurement row", taken); bad = 1
for q, w in want.items():
    v = got.get(q)
    if v is None or abs(v - w) > 1e-9 * abs(w) + 1e-12:
        print(q, "stored", v, "want", w); bad = 1
# ZA-2115 at 2000 rpm (Qiu et al. 2006): BPFO 236.4 Hz, BPFI 296.9 Hz
e = {l["label"]: l["expected_hz"] for l in an["envelope"]["lines"]}
for k, hz in (("BPFO", 236.4), ("BPFI", 296.9)):
    if abs(e[k] - hz) > 0.005 * hz:
        print(k, e[k], "want", hz); bad = 1
sys.exit(bad)
EOF
fi
