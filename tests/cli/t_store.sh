# vibra store: init, add, import, duplicates, bad input leaving the store
# unchanged, imports killed with SIGKILL at seeded random moments, four
# concurrent writers, a corrupt and a newer store refused, an online backup
# (issue 16). Databases are inspected with Python's sqlite3 module (Debian's
# python3, with numpy for the synthetic records).
PY=/usr/bin/python3

cat >"$WORK/route.yaml" <<'EOF'
machines:
  - name: pump-3
    rpm: 1480
    iso_group: 2
    foundation: rigid
    bearings:
      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}
    points:
      - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2, sensitivity: 1.0}
      - {name: DE-V, bearing: DE, direction: vertical, units: m/s2, sensitivity: 1.0}
  - name: fan-1
    rpm: 990
    iso_group: 1
    foundation: flexible
    points:
      - {name: NDE-A, direction: axial, units: g, sensitivity: 1.0}
EOF

# gen DIR N SEED: N one-second records (fs 5120 Hz, m/s^2) per point under
# DIR/{machine}/{point}/{taken}.csv, one a week from 2026-01-05; 1x line and an
# outer-race-like burst train growing with the week, noise seeded.
gen() {
  "$PY" - "$1" "$2" "$3" <<'EOF'
import os, sys, datetime
import numpy as np
root, n, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rng = np.random.default_rng(seed)
fs = 5120
t = np.arange(fs) / fs
points = {("pump-3", "DE-H"): 1480, ("pump-3", "DE-V"): 1480, ("fan-1", "NDE-A"): 990}
t0 = datetime.datetime(2026, 1, 5, 8, 0, 0)
for (m, p), rpm in points.items():
    d = os.path.join(root, m, p)
    os.makedirs(d, exist_ok=True)
    f1 = rpm / 60
    for w in range(n):
        x = 2.0 * np.sin(2 * np.pi * f1 * t) + 0.3 * rng.standard_normal(fs)
        x += (0.05 + 0.05 * w) * np.sin(2 * np.pi * 3000 * t) * (np.sin(2 * np.pi * 3.585 * f1 * t) > 0.95)
        stamp = (t0 + datetime.timedelta(days=7 * w, minutes=5 * len(p))).strftime("%Y-%m-%dT%H-%M-%S")
        with open(os.path.join(d, stamp + ".csv"), "w") as f:
            f.write("t,acc_m_s2\n")
            for ti, xi in zip(t, x):
                f.write("%.10f,%.6g\n" % (ti, xi))  # k/5120 is exact in 10 decimals
EOF
}

# sql DB QUERY: the first column of the first row.
sql() { "$PY" -c 'import sqlite3, sys
c = sqlite3.connect(sys.argv[1]); r = c.execute(sys.argv[2]).fetchone(); print(r[0] if r else "")' "$1" "$2"; }
# dump DB: the SHA-256 of a logical dump of every table (the contents, not the bytes).
dump() { "$PY" -c 'import hashlib, sqlite3, sys
c = sqlite3.connect(sys.argv[1])
print(hashlib.sha256("\n".join(c.iterdump()).encode()).hexdigest())' "$1"; }
# complete DB REF: 1 when every measurement of DB has all its value rows (the
# quantities REF, a store of a complete import, holds for that point), its
# findings ranked 1..n without a gap, and its spectrum; else the first bad id.
complete() { "$PY" -c 'import sqlite3, sys
c = sqlite3.connect(sys.argv[1]); c.execute("ATTACH ? AS ref", (sys.argv[2],))
bad = c.execute("""SELECT m.id FROM measurement m
  WHERE (SELECT count(*) FROM value v WHERE v.measurement_id = m.id)
        != (SELECT count(DISTINCT quantity) FROM ref.value r WHERE r.point_id = m.point_id)
     OR NOT EXISTS (SELECT 1 FROM spectrum s WHERE s.measurement_id = m.id)
     OR (SELECT coalesce(max(rank), 0) - count(*) FROM finding f WHERE f.measurement_id = m.id) != 0
  LIMIT 1""").fetchone()
print(1 if bad is None else "measurement %d" % bad[0])' "$1" "$2"; }

gen "$WORK/season" 4 7

case_begin "init: a store from the route; a second init on the same file refused"
run store init "$WORK/s.db" --route "$WORK/route.yaml"
expect_status 0
expect_stdout_has "2 machines, 3 points"
[ "$(sql "$WORK/s.db" 'SELECT count(*) FROM point')" = 3 ] || fail "points not stored"
run store init "$WORK/s.db" --route "$WORK/route.yaml"
expect_status 2
expect_stderr_has "already exists"
printf 'machines:\n  - name: x\n    rpm: -3\n' >"$WORK/bad_route.yaml"
run store init "$WORK/bad.db" --route "$WORK/bad_route.yaml"
expect_status 2
[ ! -e "$WORK/bad.db" ] || fail "a store was left by a refused init"

DE1="$WORK/season/pump-3/DE-H/2026-01-05T08-20-00.csv"
case_begin "add: one measurement with its values, findings and spectrum"
run store add "$WORK/s.db" "$DE1" --machine pump-3 --point DE-H --taken 2026-01-05T08:20:00
expect_status 0
expect_stdout_has "as measurement 1"
[ "$(sql "$WORK/s.db" 'SELECT count(*) FROM measurement')" = 1 ] || fail "no measurement row"
[ "$(sql "$WORK/s.db" 'PRAGMA journal_mode')" = wal ] || fail "not in WAL mode"
NV=$(sql "$WORK/s.db" 'SELECT count(*) FROM value')
[ "$NV" -ge 10 ] || fail "only $NV value rows"
[ "$(sql "$WORK/s.db" "SELECT taken FROM measurement")" = 2026-01-05T08:20:00 ] || fail "taken"
[ "$(sql "$WORK/s.db" "SELECT keep FROM measurement")" = reference ] || fail "keep"
[ "$(sql "$WORK/s.db" 'SELECT count(*) FROM spectrum')" = 1 ] || fail "no spectrum row"
[ "$(complete "$WORK/s.db" "$WORK/s.db")" = 1 ] || fail "incomplete measurement"
# the stored velocity RMS is the one `vibra levels` computes (measure.h)
run levels "$DE1" --group 2 --format json
want=$(grep -o '"velocity_rms_mm_s": [-+0-9.eE]*' "$WORK/stdout" | head -1 | sed 's/.*: //')
got=$(sql "$WORK/s.db" "SELECT value FROM value WHERE quantity = 'velocity_rms'")
expect_near "$got" "$want" 1e-9 velocity_rms
sha=$(sha256sum "$DE1" | cut -d' ' -f1)
[ "$(sql "$WORK/s.db" 'SELECT sha256 FROM measurement')" = "$sha" ] || fail "sha256 differs from sha256sum's"

case_begin "the same file again: a note, exit 0, no new row"
before=$(dump "$WORK/s.db")
cp "$DE1" "$WORK/copy_of_de1.csv"
run store add "$WORK/s.db" "$WORK/copy_of_de1.csv" --machine pump-3 --point DE-V --taken 2026-02-01
expect_status 0
expect_stderr_has "already stored as measurement 1"
expect_stdout_empty
[ "$(dump "$WORK/s.db")" = "$before" ] || fail "store changed by a duplicate"

case_begin "--keep raw stores the samples in SI (float64), 5120 of them"
DV1="$WORK/season/pump-3/DE-V/2026-01-05T08-20-00.csv"
run store add "$WORK/s.db" "$DV1" --machine pump-3 --point DE-V --taken 2026-01-05T08:20:00 --keep raw
expect_status 0
[ "$(sql "$WORK/s.db" 'SELECT length(samples) FROM signal')" = 40960 ] || fail "samples blob"
# the first sample read back against the file's (m/s^2 stored as m/s^2)
first=$(sed -n 2p "$DV1" | cut -d, -f2)
got=$("$PY" -c 'import sqlite3, struct, sys
b = sqlite3.connect(sys.argv[1]).execute("SELECT samples FROM signal").fetchone()[0]
print(repr(struct.unpack("<d", b[:8])[0]))' "$WORK/s.db")
expect_near "$got" "$first" 1e-12 first_sample

case_begin "bad input: exit 2, a message naming the file and field, the store unchanged"
awk 'BEGIN { print "t,vel_mm_s"; for (k = 0; k < 2048; k++) printf "%.4f,%.4f\n", k / 1000, sin(k / 7) }' >"$WORK/velocity.csv"
before=$(dump "$WORK/s.db")
while read -r want words args; do
  # shellcheck disable=SC2086
  run store add "$WORK/s.db" $args
  [ "$STATUS" -eq "$want" ] || fail "'$args': exit $STATUS, want $want: $(cat "$WORK/stderr")"
  grep -q -- "$words" "$WORK/stderr" || fail "'$args': stderr lacks '$words': $(cat "$WORK/stderr")"
  [ "$(dump "$WORK/s.db")" = "$before" ] || fail "'$args' changed the store"
done <<EOF
2 pump-9 $DE1 --machine pump-9 --point DE-H --taken 2026-01-05
2 machine $DE1 --machine pump-9 --point DE-H --taken 2026-01-05
2 DE-X $DE1 --machine pump-3 --point DE-X --taken 2026-01-05
2 ISO.8601 $DE1 --machine pump-3 --point DE-H --taken 2026-02-30T10:00:00
2 taken $DE1 --machine pump-3 --point DE-H --taken yesterday
2 --taken $DE1 --machine pump-3 --point DE-H
2 mm/s $WORK/velocity.csv --machine pump-3 --point DE-H --taken 2026-01-06
2 velocity.csv $WORK/velocity.csv --machine pump-3 --point DE-H --taken 2026-01-06
3 no-such.csv $WORK/no-such.csv --machine pump-3 --point DE-H --taken 2026-01-06
EOF

case_begin "import: every file of a season; refused files reported, the others kept, exit 2"
mkdir -p "$WORK/season/pump-9/DE-H" "$WORK/season/pump-3/DE-H/notes"
cp "$DE1" "$WORK/season/pump-9/DE-H/2026-01-05T08-20-00.csv"
cp "$DE1" "$WORK/season/pump-3/DE-H/2026-13-05T08-20-00.csv"
printf 'x\n' >"$WORK/season/pump-3/DE-H/README.txt"
run store init "$WORK/i.db" --route "$WORK/route.yaml"
run store import "$WORK/i.db" "$WORK/season" --pattern '{machine}/{point}/{taken}.csv'
expect_status 2
expect_stdout_has "12 added, 0 duplicates (already stored), 2 refused, 1 skipped"
expect_stderr_has "pump-9"
expect_stderr_has "2026-13-05T08-20-00"
[ "$(sql "$WORK/i.db" 'SELECT count(*) FROM measurement')" = 12 ] || fail "measurement count"
[ "$(sql "$WORK/i.db" "SELECT count(*) FROM measurement WHERE taken = '2026-01-26T08:20:00'")" = 2 ] ||
  fail "the time stamps of the file names"
[ "$(complete "$WORK/i.db" "$WORK/i.db")" = 1 ] || fail "incomplete measurement"
# the file refused for its date (a copy of DE1) is absent; the copy under pump-9 too
rm -r "$WORK/season/pump-9" "$WORK/season/pump-3/DE-H/2026-13-05T08-20-00.csv"

case_begin "import again: everything a duplicate, nothing stored twice (a folder link loop not followed)"
before=$(dump "$WORK/i.db")
ln -s .. "$WORK/season/pump-3/loop"
run store import "$WORK/i.db" "$WORK/season"
rm "$WORK/season/pump-3/loop"
expect_status 0
expect_stdout_has "0 added, 12 duplicates"
[ "$(dump "$WORK/i.db")" = "$before" ] || fail "store changed by a repeated import"

case_begin "import: patterns with unknown fields or no {taken} are usage errors"
run store import "$WORK/i.db" "$WORK/season" --pattern '{machine}/{sensor}/{taken}.csv'
expect_status 2
expect_stderr_has "unknown field '{sensor}'"
run store import "$WORK/i.db" "$WORK/season" --pattern '{machine}/{point}/x.csv'
expect_status 2
expect_stderr_has "{taken}"
run store import "$WORK/i.db" "$WORK/season/pump-3" --pattern '{point}/{taken}.csv' --machine pump-3
expect_status 0
expect_stdout_has "0 added, 8 duplicates"

case_begin "import killed with SIGKILL at 10 seeded random moments: clean, nothing partial"
gen "$WORK/long" 14 11
run store init "$WORK/k0.db" --route "$WORK/route.yaml"
NFILES=$(find "$WORK/long" -name '*.csv' | wc -l)
# a complete import first: its duration D spreads the kills over (0.05 .. 0.95) D
cp "$WORK/k0.db" "$WORK/kref.db"
t0=$(date +%s.%N)
run store import "$WORK/kref.db" "$WORK/long"
D=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
expect_stdout_has "$NFILES added"
seed=16
for i in 1 2 3 4 5 6 7 8 9 10; do
  rm -f "$WORK/k.db" "$WORK/k.db-wal" "$WORK/k.db-shm"
  cp "$WORK/k0.db" "$WORK/k.db"
  delay=$(awk -v s=$((seed + i)) -v d="$D" 'BEGIN { srand(s); printf "%.3f", d * (0.05 + 0.9 * rand()) }')
  "$VIBRA" store import "$WORK/k.db" "$WORK/long" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  run store check "$WORK/k.db"
  [ "$STATUS" -eq 0 ] || fail "kill $i (after $delay s): check: $(cat "$WORK/stderr")"
  n=$(sql "$WORK/k.db" 'SELECT count(*) FROM measurement')
  [ "$(complete "$WORK/k.db" "$WORK/kref.db")" = 1 ] || fail "kill $i (after $delay s, $n stored): partial measurement"
  # the import started again stores exactly what is missing
  run store import "$WORK/k.db" "$WORK/long"
  expect_status 0
  expect_stdout_has "$((NFILES - n)) added, $n duplicates"
  [ "$(sql "$WORK/k.db" 'SELECT count(*) FROM measurement')" = "$NFILES" ] || fail "kill $i: lost files"
  echo "# kill $i after $delay s: $n of $NFILES stored" >>"$WORK/kills"
done
# most kills land inside the import (some may land before the first or after the last commit)
mid=$(awk -v n="$NFILES" '$7 > 0 && $7 < n' "$WORK/kills" | wc -l)
[ "$mid" -ge 3 ] || fail "only $mid of 10 kills landed mid-import: $(cat "$WORK/kills")"

case_begin "four concurrent writers lose nothing"
run store init "$WORK/c.db" --route "$WORK/route.yaml"
for w in 1 2 3 4; do
  (
    bad=0
    for f in "$WORK"/long/pump-3/DE-H/*.csv; do
      b=$(basename "$f" .csv)
      # each writer its own copy of the bytes (a distinct hash): w in a comment line
      { echo "# writer $w"; cat "$f"; } >"$WORK/w$w-$b.csv"
      "$VIBRA" store add "$WORK/c.db" "$WORK/w$w-$b.csv" --machine pump-3 --point DE-H \
        --taken "$b" >/dev/null 2>>"$WORK/w$w.err" || bad=1
    done
    exit $bad
  ) &
  eval "pid$w=\$!"
done
for w in 1 2 3 4; do
  eval "wait \$pid$w" || fail "writer $w failed: $(cat "$WORK/w$w.err")"
done
[ "$(sql "$WORK/c.db" 'SELECT count(*) FROM measurement')" = 56 ] || fail "stored $(sql "$WORK/c.db" 'SELECT count(*) FROM measurement') of 56"
[ "$(complete "$WORK/c.db" "$WORK/i.db")" = 1 ] || fail "partial measurement"
run store check "$WORK/c.db"
expect_status 0

case_begin "a corrupt store: exit 2, the file unchanged"
cp "$WORK/i.db" "$WORK/bad.db"
size=$(wc -c <"$WORK/bad.db")
"$PY" -c 'import sys
f = open(sys.argv[1], "r+b"); f.seek(4096 * 3); f.write(bytes(range(256)) * 8); f.close()' "$WORK/bad.db"
cp "$WORK/bad.db" "$WORK/bad.orig"
run store check "$WORK/bad.db"
expect_status 2
expect_stderr_has "bad.db"
cmp -s "$WORK/bad.db" "$WORK/bad.orig" || fail "check changed the corrupt file"
# every page after the first scrambled: whatever an add reads is damaged
cp "$WORK/i.db" "$WORK/bad2.db"
"$PY" -c 'import os, sys
f = open(sys.argv[1], "r+b"); n = os.path.getsize(sys.argv[1])
for off in range(4096, n, 4096): f.seek(off); f.write(bytes((37 * k + 11) % 256 for k in range(1024)))
f.close()' "$WORK/bad2.db"
cp "$WORK/bad2.db" "$WORK/bad2.orig"
{ echo "# another copy"; cat "$DE1"; } >"$WORK/fresh.csv"
run store add "$WORK/bad2.db" "$WORK/fresh.csv" --machine pump-3 --point DE-H --taken 2026-05-01
expect_status 2
expect_stderr_has "bad2.db' is damaged"
cmp -s "$WORK/bad2.db" "$WORK/bad2.orig" || fail "add changed the corrupt file"
run store import "$WORK/bad2.db" "$WORK/season"
expect_status 2
cmp -s "$WORK/bad2.db" "$WORK/bad2.orig" || fail "import changed the corrupt file"
head -c $((size / 3)) "$WORK/i.db" >"$WORK/cut.db"
cp "$WORK/cut.db" "$WORK/cut.orig"
run store check "$WORK/cut.db"
expect_status 2
cmp -s "$WORK/cut.db" "$WORK/cut.orig" || fail "check changed the truncated file"
printf 'not a database\n' >"$WORK/text.db"
run store add "$WORK/text.db" "$DE1" --machine pump-3 --point DE-H --taken 2026-05-01
expect_status 2
expect_stderr_has "not a vibra store"

case_begin "a store of a newer schema version: refused, unchanged"
cp "$WORK/i.db" "$WORK/new.db"
"$PY" -c 'import sqlite3, sys
c = sqlite3.connect(sys.argv[1]); c.execute("PRAGMA user_version = 3"); c.commit()' "$WORK/new.db"
cp "$WORK/new.db" "$WORK/new.orig"
run store add "$WORK/new.db" "$DE1" --machine pump-3 --point DE-H --taken 2026-05-01
expect_status 2
expect_stderr_has "newer"
run store check "$WORK/new.db"
expect_status 2
cmp -s "$WORK/new.db" "$WORK/new.orig" || fail "the newer store was changed"

case_begin "backup of a store being written: a complete copy that checks clean"
run store init "$WORK/live.db" --route "$WORK/route.yaml"
"$VIBRA" store import "$WORK/live.db" "$WORK/long" >/dev/null 2>&1 &
pid=$!
sleep 0.3
run store backup "$WORK/live.db" "$WORK/live-copy.db"
expect_status 0
wait "$pid"
run store check "$WORK/live-copy.db"
expect_status 0
n=$(sql "$WORK/live-copy.db" 'SELECT count(*) FROM measurement')
[ "$(complete "$WORK/live-copy.db" "$WORK/i.db")" = 1 ] || fail "partial measurement in the copy ($n)"
run store backup "$WORK/live.db" "$WORK/live-copy.db"
expect_status 2
expect_stderr_has "already exists"
