# vibra trend and vibra alarms on a store made by 'vibra store init' and filled
# with designed histories by SQL INSERTs (python3's sqlite3, parameters bound):
# pump-3/DE-H velocity_rms: five weekly baseline values around 1 mm/s, then
# +0.2 mm/s a week (baseline alert 2.5 at the 13th, ISO group 2 rigid B/C
# 2.8 at the 14th, projected to danger 4.5 at 21.5 weeks); envelope_bpfo
# steady; NDE-V steady. Dates worked out by hand from 2026-01-05T08:00:00.

T=$WORK/t
mkdir -p "$T"
cat >"$T/route.yaml" <<'EOF'
machines:
  - name: pump-3
    rpm: 1480
    iso_group: 2
    foundation: rigid
    bearings:
      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}
    points:
      - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2, sensitivity: 1.0}
      - {name: NDE-V, direction: vertical, units: m/s2, sensitivity: 1.0}
EOF

# fill DB: the designed histories, one transaction.
fill() {
  python3 - "$1" <<'EOF'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
t0 = 1767600000  # 2026-01-05T08:00:00
pid = {n: i for n, i in db.execute("select p.name, p.id from point p join machine m on "
                                   "m.id = p.machine_id where m.name = 'pump-3'")}
serial = 0
def add(point, t, values):
    global serial
    serial += 1
    c = db.execute("insert into measurement(point_id, taken, taken_s, fs_hz, n_samples, units, "
                   "source, sha256, keep, added) values (?, strftime('%Y-%m-%dT%H:%M:%S', ?, "
                   "'unixepoch'), ?, 25600, 25600, 'm/s^2', 'test', ?, 'reference', "
                   "'2026-01-01T00:00:00')", (pid[point], t, t, "%064d" % serial))
    for q, v in values.items():
        db.execute("insert into value values (?, ?, ?, ?, ?)", (c.lastrowid, pid[point], q, t, v))
base = [1.0, 1.1, 0.9, 1.0, 1.05]
for i in range(15):
    v = base[i] if i < 5 else 1.0 + 0.2 * (i - 4)
    add("DE-H", t0 + i * 7 * 86400, {"velocity_rms": v, "envelope_bpfo": 0.5})
for i in range(6):
    add("NDE-V", t0 + i * 7 * 86400 + 600, {"velocity_rms": 1.0})
db.commit()
EOF
}

DB=$T/s.db
case_begin "store for the trend cases"
run store init "$DB" --route "$T/route.yaml"
expect_status 0
fill "$DB" || fail "filling the store"
sum_before=$(cksum <"$DB")

case_begin "trend of one point as CSV: states from the baseline and the ISO zones"
run trend "$DB" --machine pump-3 --point DE-H
expect_status 0
expect_stdout_has '^machine,point,taken,velocity_rms_mm_s,state,by$'
expect_stdout_has '^# .*ISO 10816-3 zone boundaries A/B 1.4, B/C 2.8, C/D 4.5'
expect_stdout_has '^# .*baseline: median of the first 5 = 1;'
n=$(grep -vc '^#' "$WORK/stdout"); [ "$n" -eq 16 ] || fail "$n lines, want header + 15"
[ "$(csv_field 12 5)" = ok ] || fail "row 12: $(csv_field 12 5), want ok"
[ "$(csv_field 13 5),$(csv_field 13 6)" = alert,baseline ] || fail "row 13: $(csv_field 13 5),$(csv_field 13 6)"
[ "$(csv_field 14 6)" = absolute+baseline ] || fail "row 14: $(csv_field 14 6)"
[ "$(csv_field 13 3)" = 2026-03-30T08:00:00 ] || fail "row 13 taken $(csv_field 13 3)"
expect_near "$(csv_field 15 4)" 3.0 1e-12 "last value"

case_begin "trend JSON: limits and the projection to the ISO danger limit"
run trend "$DB" --machine pump-3 --point DE-H --format json
expect_status 0
expect_number median 1.0 1e-15
expect_number slope_per_day 0.028571428571428571 1e-9
expect_number danger 4.5 1e-15 3
expect_stdout_has '"danger_at": "2026-06-04T20:00:00"'
expect_stdout_has '"assumption": "estimate under linear growth'

case_begin "--since keeps the later measurements, states unchanged"
run trend "$DB" --machine pump-3 --point DE-H --since 2026-03-01
expect_status 0
n=$(grep -vc '^#' "$WORK/stdout"); [ "$n" -eq 8 ] || fail "$n lines, want header + 7"
[ "$(csv_field 5 3),$(csv_field 5 5)" = 2026-03-30T08:00:00,alert ] || fail "row 5: $(csv_field 5 3),$(csv_field 5 5)"

case_begin "every point of the machine without --point"
run trend "$DB" --machine pump-3
expect_status 0
n=$(grep -vc '^#' "$WORK/stdout"); [ "$n" -eq 22 ] || fail "$n lines, want header + 21"
expect_stdout_has '^pump-3,NDE-V,2026-01-05T08:10:00,1,ok,$'

case_begin "another quantity: envelope_bpfo in m/s^2"
run trend "$DB" --machine pump-3 --point DE-H --quantity envelope_bpfo
expect_status 0
expect_stdout_has '^machine,point,taken,envelope_bpfo_m_s2,state,by$'
grep -v '^#' "$WORK/stdout" | tail -n +2 | grep -qv ',ok,$' && fail "a steady envelope in alarm"

case_begin "--plot writes an SVG of the trend"
run trend "$DB" --machine pump-3 --plot "$T/trend.svg" --plot-data "$T/trend.csv"
expect_status 0
grep -q '<svg' "$T/trend.svg" 2>/dev/null || fail "no SVG written"
grep -q '^1,2,,[0-9.]*,4.5,$' "$T/trend.csv" 2>/dev/null || fail "no zone C band up to C/D 4.5"
grep -q 'projection' "$T/trend.csv" 2>/dev/null || fail "no projection in the plot data"

case_begin "alarms: the point in alert with the date it first held"
run alarms "$DB"
expect_status 0
expect_stdout_has 'pump-3 .*DE-H .*velocity_rms .*alert .*2026-04-13T08:00:00 2026-03-30T08:00:00'
n=$(wc -l <"$WORK/stdout"); [ "$n" -eq 2 ] || fail "$n lines, want header + 1"
run alarms "$DB" --format json
expect_status 0
expect_stdout_has '"since": "2026-03-30T08:00:00"'
expect_number ratio 0.66666666666666667 1e-12

case_begin "the store is unchanged by trend and alarms (read-only)"
[ "$(cksum <"$DB")" = "$sum_before" ] || fail "the store changed"

case_begin "bad input: exit 2 with the name at fault"
for args in "--machine pump-9|pump-9" "--machine pump-3 --point NDE-X|NDE-X" \
            "--machine pump-3 --quantity velocity|velocity" "--machine pump-3 --since 2026-02-30|ISO 8601" \
            "--point DE-H|--machine"; do
  a=${args%%|*}; want=${args#*|}
  # shellcheck disable=SC2086
  run trend "$DB" $a
  expect_status 2
  expect_stderr_has "$want"
done
run alarms "$DB" --machine pump-9
expect_status 2
expect_stderr_has pump-9
printf 'taken,value\n2026-01-01,1\n' >"$T/not.db"
run trend "$T/not.db" --machine pump-3
expect_status 2
expect_stderr_has 'not a vibra store'
run alarms "$T/not.db"
expect_status 2
run trend "$T/missing.db" --machine pump-3
expect_status 3

case_begin "read-only access while another process writes"
python3 - "$DB" "$T/started" <<'EOF' &
import sqlite3, sys, time
db = sqlite3.connect(sys.argv[1], isolation_level=None)
db.execute("pragma journal_mode=wal")
db.execute("begin immediate")
pid = db.execute("select id from point where name = 'DE-H'").fetchone()[0]
t = 1767600000 + 15 * 7 * 86400
c = db.execute("insert into measurement(point_id, taken, taken_s, fs_hz, n_samples, units, source, "
               "sha256, keep, added) values (?, '2026-04-20T08:00:00', ?, 25600, 25600, 'm/s^2', "
               "'test', 'w', 'reference', '2026-01-01T00:00:00')", (pid, t))
db.execute("insert into value values (?, ?, 'velocity_rms', ?, 3.2)", (c.lastrowid, pid, t))
open(sys.argv[2], "w").close()
time.sleep(3)
db.execute("commit")
EOF
writer=$!
i=0; while [ ! -f "$T/started" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
run trend "$DB" --machine pump-3 --point DE-H
expect_status 0
n=$(grep -vc '^#' "$WORK/stdout"); [ "$n" -eq 16 ] || fail "during the write: $n lines, want 16"
wait $writer
run trend "$DB" --machine pump-3 --point DE-H
n=$(grep -vc '^#' "$WORK/stdout"); [ "$n" -eq 17 ] || fail "after the write: $n lines, want 17"
