# The condition-monitoring chain end to end (issue 16) on the synthetic plant
# of fleet_synth.py (seeded): route -> store init -> import of 20 weeks x 6
# points -> alarms -> trend -> fleet report. The expected alarms and their
# first-held dates come from the generator's design (truth.json: the impact
# ratios and the unbalance step against the route's baseline rule and the ISO
# group 2 rigid boundaries), not from a vibra run; see fleet_synth.py.
PY=""
for p in python3 /usr/bin/python3; do
  if "$p" -c 'import numpy' 2>/dev/null; then PY=$p; break; fi
done
PLANT=$WORK/plant
DB=$WORK/plant.db

case_begin "the synthetic plant is generated (seeded, 120 records)"
if [ -z "$PY" ]; then
  fail "no python3 with numpy (python3-numpy is one of the Makefile's packages)"
else
  "$PY" "$SRC/tests/cli/fleet_synth.py" "$PLANT" --seed 16 >"$WORK/synth.out" 2>&1 ||
    fail "fleet_synth.py: $(cat "$WORK/synth.out")"
  n=$(find "$PLANT" -name '*.csv' | wc -l)
  [ "$n" -eq 120 ] || fail "$n records, want 120"
fi

case_begin "store init from the route"
run store init "$DB" --route "$PLANT/route.yaml"
expect_status 0
[ -s "$DB" ] || fail "no store written"

case_begin "import of the whole season stores 120 measurements"
run store import "$DB" "$PLANT" --pattern '{machine}/{point}/{taken}.csv'
expect_status 0
run store check "$DB"
expect_status 0

case_begin "the same files imported again are recognised, nothing new stored"
run store import "$DB" "$PLANT" --pattern '{machine}/{point}/{taken}.csv'
expect_status 0
"$PY" - "$DB" <<'EOF' || fail "measurement count"
import sqlite3, sys
n = sqlite3.connect(sys.argv[1]).execute("SELECT count(*) FROM measurement").fetchone()[0]
sys.exit(0 if n == 120 else print("measurements:", n) or 1)
EOF

case_begin "alarms: the designed alarms hold, with their first-held dates"
run alarms "$DB" --format json
expect_status 0
cp "$WORK/stdout" "$WORK/alarms.json"
"$PY" - "$PLANT/truth.json" "$WORK/alarms.json" <<'EOF' || fail "alarms differ from the design"
import json, sys
truth = json.load(open(sys.argv[1]))
got = json.load(open(sys.argv[2]))["alarms"]
key = lambda a: (a["machine"], a["point"], a["quantity"])
have = {key(a): a for a in got}
bad = 0
for e in truth["alarms"]:
    a = have.get(key(e))
    if a is None:
        print("missing alarm", key(e)); bad = 1; continue
    if a["state"] != e["state"] or a["since"] != e["since"]:
        print("alarm", key(e), "is", a["state"], "since", a["since"],
              "want", e["state"], "since", e["since"]); bad = 1
# The healthy points raise nothing; no danger beyond the designed ones.
expected_points = {(e["machine"], e["point"]) for e in truth["alarms"]}
danger_points = {(e["machine"], e["point"]) for e in truth["alarms"] if e["state"] == "danger"}
for a in got:
    p = (a["machine"], a["point"])
    if p not in expected_points:
        print("unexpected alarm at a healthy point:", key(a), a["state"]); bad = 1
    elif a["state"] == "danger" and p not in danger_points:
        print("unexpected danger:", key(a)); bad = 1
# Worst first: by the ratio of the latest value to its danger limit.
r = [a["ratio"] for a in got]
if r != sorted(r, reverse=True):
    print("not worst first:", r); bad = 1
sys.exit(bad)
EOF

case_begin "trend of envelope_bpfo at pump-3 DE-H: flat baseline, then the rise"
run trend "$DB" --machine pump-3 --point DE-H --quantity envelope_bpfo --format json
expect_status 0
cp "$WORK/stdout" "$WORK/trend.json"
"$PY" - "$PLANT/truth.json" "$WORK/trend.json" <<'EOF' || fail "no rise in the trend"
import json, sys
truth = json.load(open(sys.argv[1]))
s = json.load(open(sys.argv[2]))["points"][0]["samples"]
v = [x["value"] for x in s]
ratio = truth["defect"]["ratio_by_week"]
if len(v) != len(ratio):
    sys.exit(print("samples:", len(v), "want", len(ratio)) or 1)
base = sorted(v[:5])[2]
bad = 0
# the envelope line follows the impact amplitude: within 25 % of the design ratio
for k, (x, want) in enumerate(zip(v, ratio)):
    if abs(x / base - want) > 0.25 * want:
        print("week", k, "value/baseline", x / base, "design", want); bad = 1
if not v[-1] > 10 * base:
    print("latest", v[-1], "not 10x the baseline", base); bad = 1
if s[-1]["state"] != "danger":
    print("latest state", s[-1]["state"]); bad = 1
sys.exit(bad)
EOF

case_begin "the fleet report of the store (read-only: the file unchanged) shows the states and the alarms"
sum0=$(cksum <"$DB")
run report "$DB" -o "$WORK/plant.html"
expect_status 0
[ "$(cksum <"$DB")" = "$sum0" ] || fail "the report changed the store file"
for s in 'Machine pump-3' 'Machine fan-1' 'Machine gearbox-1' 'Alarms, worst first' \
  'st-danger' 'envelope_bpfo (m/s^2)' 'outer race'; do
  grep -q "$s" "$WORK/plant.html" || fail "report lacks '$s'"
done
n=$(grep -o '<svg' "$WORK/plant.html" | wc -l)
[ "$n" -ge 12 ] || fail "report has $n figures, want a trend and a spectrum per point (>= 12)"

case_begin "a machine's page"
run report "$DB" --machine fan-1 -o "$WORK/fan.html"
expect_status 0
grep -q 'Machine fan-1' "$WORK/fan.html" || fail "no fan section"
grep -q 'Machine pump-3' "$WORK/fan.html" && fail "the fan page holds the pump"
run report "$DB" --machine pump-4 -o "$WORK/none.html"
expect_status 2
expect_stderr_has "pump-4"
[ -e "$WORK/none.html" ] && fail "a page was written for an unknown machine"

case_begin "report: a SQLite file that is not a store, and --machine without a store"
"$PY" -c 'import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); c.execute("CREATE TABLE t(x)"); c.commit()' \
  "$WORK/other.db"
run report "$WORK/other.db" -o "$WORK/other.html"
expect_status 2
expect_stderr_has "not a vibra store"
run report "$SRC/examples/sdof.yaml" --machine pump-3 -o "$WORK/x.html"
expect_status 2
expect_stderr_has "needs a measurement store"
run report "$DB" --rpm 1480 -o "$WORK/x.html"
expect_status 2
expect_stderr_has "takes --machine and --title"
