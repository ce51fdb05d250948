# vibra batch: CSV and YAML manifests, bad rows, duplicate ids, --resume after a SIGKILL,
# an incomplete last row cut, SQLite and JSON-lines output, grid and LHS studies.

B=$WORK/b
mkdir -p "$B"
# A sine record in m/s2 (rspec, gm) and a machine signal (spectrum, levels, srs).
awk 'BEGIN { print "time,acc (m/s^2)"; pi = 3.14159265358979; f = 1.7; dt = 1 / (200 * f);
  for (i = 0; i < 40 * 200; i++) { t = i * dt; printf "%.10g,%.10g\n", t, 2.385 * sin(2 * pi * f * t) } }' >"$B/sine.csv"
sh "$SRC/examples/make-signal.sh" "$B/sig.csv" 1 4096
cp "$SRC/examples/two-dof.yaml" "$SRC/examples/sdof-forced.yaml" "$B/"

# rows FILE [KEEP_OUTPUT]: the rows of a CSV/JSONL/SQLite result sorted by id, seconds left out
# (and output, unless KEEP_OUTPUT is 1, the default).
rows() {
  python3 - "$1" "${2:-1}" <<'EOF'
import csv, json, sqlite3, sys
p, keep = sys.argv[1], sys.argv[2] == "1"
if p.endswith(".csv"):
    rs = list(csv.DictReader(open(p, newline="")))
elif p.endswith(".jsonl"):
    rs = [json.loads(l) for l in open(p)]
else:
    c = sqlite3.connect(p); c.row_factory = sqlite3.Row
    rs = [dict(r) for r in c.execute("select * from results")]
for r in sorted(rs, key=lambda r: r["id"]):
    r.pop("seconds")
    # spectrum plans its FFT with FFTW_MEASURE, whose choice of algorithm (and so the
    # last bit of some values) can change from run to run: its output is not compared.
    if not keep or r["command"] == "spectrum": r.pop("output")
    print(json.dumps({k: str(v) for k, v in r.items()}, sort_keys=True))
EOF
}
# field FILE ID COLUMN: one value of a CSV result.
field() {
  python3 -c 'import csv,sys
for r in csv.DictReader(open(sys.argv[1], newline="")):
    if r["id"] == sys.argv[2]: print(r[sys.argv[3]])' "$1" "$2" "$3"
}
# output_of FILE ID: the stored output of a task into $WORK/task_out.
output_of() {
  python3 -c 'import csv,sys
for r in csv.DictReader(open(sys.argv[1], newline="")):
    if r["id"] == sys.argv[2]: sys.stdout.write(r["output"])' "$1" "$2" >"$WORK/task_out"
}

cat >"$B/m.csv" <<'EOF'
id,command,input,options
rs,rspec,sine.csv,--periods 1:2:2 --damping 0.05
gm,gm,sine.csv,
srs,srs,sig.csv,"--freqs 10:1000 --per-octave 3"
sp,spectrum,sig.csv,--nfft 1024 --format json
lv,levels,sig.csv,--format json
md,modes,two-dof.yaml,--format json
fr,frf,two-dof.yaml,"--input x1 --output x2 --from-hz 0.5 --to-hz 5 --points 5"
EOF

case_begin "batch: a CSV manifest of seven commands, each output equal to a direct run"
run batch "$B/m.csv" --out "$B/r1.csv" --jobs 2
expect_status 0
expect_stderr_has "7 of 7 tasks run.*7 ok, 0 bad_input, 0 failed"
head -1 "$B/r1.csv" | grep -q '^id,command,input,status,exit_code,message,seconds,output$' || fail "header"
for id in rs gm srs sp lv md fr; do [ "$(field "$B/r1.csv" $id status)" = ok ] || fail "$id not ok"; done
output_of "$B/r1.csv" rs
"$VIBRA" rspec "$B/sine.csv" --periods 1:2:2 --damping 0.05 >"$WORK/direct"
cmp -s "$WORK/task_out" "$WORK/direct" || fail "rspec output differs from a direct run"
output_of "$B/r1.csv" fr
"$VIBRA" frf "$B/two-dof.yaml" --input x1 --output x2 --from-hz 0.5 --to-hz 5 --points 5 >"$WORK/direct"
cmp -s "$WORK/task_out" "$WORK/direct" || fail "frf output differs from a direct run"
output_of "$B/r1.csv" md
grep -q '"freq_hz": 1.5915494309189535' "$WORK/task_out" || fail "modes: w1 = 10 rad/s"

case_begin "batch: --jobs 1 gives the same rows as --jobs 2"
run batch "$B/m.csv" --out "$B/r1b.csv" --jobs 1
expect_status 0
[ "$(rows "$B/r1.csv")" = "$(rows "$B/r1b.csv")" ] || fail "rows differ"

case_begin "batch: --exec (a new vibra process a task) gives the rows of the default fork"
run batch "$B/m.csv" --out "$B/r1e.csv" --exec --jobs 2
expect_status 0
[ "$(rows "$B/r1e.csv")" = "$(rows "$B/r1.csv")" ] || fail "rows differ"

case_begin "batch: the long-lived workers give the rows of a process per task (--fresh)"
# Tasks of one command with different options, one after another in the same worker:
# an option of one task must not leak into the next (rs2 = rs4 = a direct run), and a
# failed task (bo) or a command that is not run in workers (sdof) changes nothing.
cat >"$B/w.csv" <<'EOF2'
id,command,input,options
rs1,rspec,sine.csv,--periods 1:2:3 --damping 0.02 --quantities sd --format json
rs2,rspec,sine.csv,--periods 1:2:2
bo,rspec,sine.csv,--no-such-option
rs3,rspec,sine.csv,--periods 0.5:2:4 --max-dt-ratio 0.05
rs4,rspec,sine.csv,--periods 1:2:2
sd,sdof,,"--m 2 --k 800 --zeta 0.05"
md,modes,two-dof.yaml,--format json
lv,levels,sig.csv,--format json
fr,frf,two-dof.yaml,"--input x1 --output x2 --from-hz 0.5 --to-hz 5 --points 5"
EOF2
run batch "$B/w.csv" --out "$B/w1.csv" --jobs 1
expect_status 0
expect_stderr_has "8 ok, 1 bad_input, 0 failed"
run batch "$B/w.csv" --out "$B/w1f.csv" --jobs 1 --fresh
expect_status 0
[ "$(rows "$B/w1.csv")" = "$(rows "$B/w1f.csv")" ] || fail "rows differ from --fresh"
output_of "$B/w1.csv" rs4
"$VIBRA" rspec "$B/sine.csv" --periods 1:2:2 >"$WORK/direct"
cmp -s "$WORK/task_out" "$WORK/direct" || fail "rs4 differs from a direct run"
run batch "$B/w.csv" --out "$B/w2.csv" --jobs 2
expect_status 0
[ "$(rows "$B/w2.csv")" = "$(rows "$B/w1f.csv")" ] || fail "--jobs 2 rows differ"

case_begin "batch: a worker killed in a task fails that task only, the next get a new worker"
# task b is a long simulation (seconds): kill its worker once a's row is written
printf 'id,command,input,options\na,rspec,sine.csv,--periods 1:2:2\nb,simulate,sdof-forced.yaml,--duration 3000 --dt 0.001 --write /dev/null\nc,rspec,sine.csv,--periods 1:2:2\n' >"$B/kw.csv"
"$VIBRA" batch "$B/kw.csv" --out "$B/k.out.csv" --jobs 1 --quiet 2>"$WORK/k.err" &
bpid=$!
w=""
for i in $(seq 1 300); do
  grep -q '^a,' "$B/k.out.csv" 2>/dev/null && w=$(pgrep -P $bpid | head -1)
  [ -n "$w" ] && break
  sleep 0.1
done
sleep 0.3
[ -n "$w" ] && kill -9 "$w"
wait $bpid; st=$?
[ -n "$w" ] || fail "no worker found"
[ $st -eq 0 ] || fail "batch exit $st: $(cat "$WORK/k.err")"
[ "$(field "$B/k.out.csv" a status)" = ok ] || fail "a not ok"
[ "$(field "$B/k.out.csv" b message)" = "killed by signal SIGKILL" ] || fail "b: $(field "$B/k.out.csv" b message)"
[ "$(field "$B/k.out.csv" c status)" = ok ] || fail "c not ok"

case_begin "batch: a task killed by a signal or failing is a failed row with the reason"
printf '#!/bin/sh\ncase "$1" in gm) kill -9 $$ ;; *) echo "vibra: error: no convergence after 2385 iterations" >&2; exit 1 ;; esac\n' >"$B/fake.sh"
chmod +x "$B/fake.sh"
printf 'id,command,input,options\nk,gm,sine.csv,\nn,modes,two-dof.yaml,\n' >"$B/fake.csv"
run batch "$B/fake.csv" --exec --vibra "$B/fake.sh"
expect_status 0
expect_stdout_has '^k,gm,.*,failed,137,killed by signal SIGKILL,'
expect_stdout_has '^n,modes,.*,failed,1,no convergence after 2385 iterations,'
expect_stderr_has "0 ok, 0 bad_input, 2 failed"

case_begin "batch: bad rows are bad_input rows and the batch goes on"
cat >"$B/bad.csv" <<'EOF'
id,command,input,options
u,nosuch,sine.csv,
mf,rspec,missing.csv,
bo,rspec,sine.csv,--no-such-option
rec,batch,m.csv,
good,gm,sine.csv,
EOF
run batch "$B/bad.csv" --out "$B/bad.jsonl"
expect_status 0
expect_stderr_has "1 ok, 4 bad_input"
python3 - "$B/bad.jsonl" <<'EOF' || fail "bad rows"
import json, sys
r = {x["id"]: x for x in map(json.loads, open(sys.argv[1]))}
assert r["u"]["status"] == "bad_input" and "unknown command 'nosuch'" in r["u"]["message"], r["u"]
assert r["mf"]["status"] == "bad_input" and "missing.csv" in r["mf"]["message"], r["mf"]
assert r["bo"]["status"] == "bad_input" and r["bo"]["exit_code"] == 2 and "no-such-option" in r["bo"]["message"], r["bo"]
assert r["rec"]["status"] == "bad_input", r["rec"]
assert r["good"]["status"] == "ok" and r["good"]["output"], r["good"]
EOF
[ "$(grep -c . "$B/bad.jsonl")" -eq 5 ] || fail "want 5 rows"
:

case_begin "batch: an options string with an open quote is refused with its line"
printf 'id,command,input,options\na,gm,sine.csv,\nbq,rspec,sine.csv,"--periods \0471:2:2"\n' >"$B/bq.csv"
run batch "$B/bq.csv"
expect_status 2
expect_stderr_has "bq.csv' line 3: options: unterminated single quote"

case_begin "batch: duplicate id names both lines, nothing written"
printf 'id,command,input,options\na,gm,sine.csv,\nb,gm,sine.csv,\na,gm,sine.csv,\n' >"$B/dup.csv"
run batch "$B/dup.csv" --out "$B/dup.out.csv"
expect_status 2
expect_stderr_has "dup.csv' line 4.*duplicate task id 'a' (first on line 2)"
[ ! -e "$B/dup.out.csv" ] || fail "an output was written"

case_begin "batch: CSV manifest header and field errors"
printf 'id,cmd,input,options\n' >"$B/h.csv"
run batch "$B/h.csv"
expect_status 2
expect_stderr_has "line 1.*header must be 'id,command,input,options'"
printf 'id,command,input,options\na,gm,"sine.csv\n' >"$B/q.csv"
run batch "$B/q.csv"
expect_status 2
expect_stderr_has "line 2.*unterminated quoted field"

case_begin "batch: YAML manifest, options as a list, unknown key suggested"
cat >"$B/y.yaml" <<'EOF'
tasks:
  - {id: a, command: rspec, input: sine.csv, options: [--periods, "1:2:2"]}
  - {id: b, command: gm, input: sine.csv}
EOF
run batch "$B/y.yaml"
expect_status 0
expect_stdout_has '^a,rspec,.*sine.csv,ok,0,'
printf 'tasks:\n  - {id: a, comand: gm, input: sine.csv}\n' >"$B/yk.yaml"
run batch "$B/yk.yaml"
expect_status 2
expect_stderr_has "yk.yaml' line 2.*unknown key 'comand' (did you mean 'command'?)"

case_begin "batch: an existing output is refused without --resume, replaced with --force"
run batch "$B/y.yaml" --out "$B/r1.csv"
expect_status 2
expect_stderr_has "exists (give --resume"
cp "$B/r1.csv" "$B/r1c.csv"
run batch "$B/y.yaml" --out "$B/r1c.csv" --force
expect_status 0
[ "$(grep -c '^[ab],' "$B/r1c.csv")" -eq 2 ] || fail "want the 2 new rows"
run batch "$B/m.csv" --out "$B/r1c.csv" --resume
expect_status 0
expect_stderr_has "7 of 7 tasks run"
[ "$(grep -c '^[a-z]*,[a-z]*,/' "$B/r1c.csv")" -eq 9 ] || fail "want the 2 rows and 7 more"

case_begin "batch: --resume refuses a results file of other columns"
printf 'id,command,input,status\n' >"$B/other.csv"
run batch "$B/m.csv" --out "$B/other.csv" --resume
expect_status 2
expect_stderr_has "columns are not this manifest's"

case_begin "batch: an incomplete last row is cut and re-run"
cp "$B/r1.csv" "$B/cut.csv"
python3 - "$B/cut.csv" <<'EOF'
import sys
p = sys.argv[1]; t = open(p, newline="").read()
lines = t.split("\n")
# drop the complete row of 'gm' and append half of it again
import csv, io
rows = list(csv.reader(io.StringIO(t, newline="")))
out = io.StringIO(newline=""); w = csv.writer(out, lineterminator="\n")
w.writerow(rows[0]); gm = None
for r in rows[1:]:
    if r[0] == "gm": gm = r
    else: w.writerow(r)
part = io.StringIO(newline=""); csv.writer(part, lineterminator="\n").writerow(gm)
open(p, "w", newline="").write(out.getvalue() + part.getvalue()[:len(part.getvalue()) // 2])
EOF
run batch "$B/m.csv" --out "$B/cut.csv" --resume
expect_status 0
expect_stderr_has "1 of 1 tasks run.*6 already"
[ "$(rows "$B/cut.csv")" = "$(rows "$B/r1.csv")" ] || fail "rows differ from the clean run"
cp "$B/bad.jsonl" "$B/cut.jsonl"
printf '{"id": "zz", "comm' >>"$B/cut.jsonl"
run batch "$B/bad.csv" --out "$B/cut.jsonl" --resume
expect_status 0
expect_stderr_has "0 of 0 tasks run"
[ "$(rows "$B/cut.jsonl")" = "$(rows "$B/bad.jsonl")" ] || fail "jsonl rows differ"

case_begin "batch: SQLite output, and --resume on it"
run batch "$B/m.csv" --out "$B/r.db" --jobs 2
expect_status 0
[ "$(rows "$B/r.db")" = "$(rows "$B/r1.csv")" ] || fail "sqlite rows differ from the CSV rows"
run batch "$B/m.csv" --out "$B/r.db" --resume
expect_status 0
expect_stderr_has "7 already in the results"
[ "$(python3 -c 'import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute("select count(*) from results").fetchone()[0])' "$B/r.db")" = 7 ] || fail "want 7 rows"

case_begin "batch: --resume after SIGKILL: every id exactly once, rows equal a clean run"
{
  echo "id,command,input,options"
  for i in 1 2 3 4 5 6; do
    echo "slow$i,simulate,sdof-forced.yaml,--duration 300 --dt 0.001 --write /dev/null"
    echo "fast$i,modes,two-dof.yaml,--format csv"
  done
} >"$B/slow.csv"
"$VIBRA" batch "$B/slow.csv" --out "$B/k.csv" --jobs 2 2>/dev/null &
bp=$!
n=0
while [ "$n" -lt 3 ] && kill -0 $bp 2>/dev/null; do
  sleep 0.2
  n=$(python3 -c 'import csv,sys; print(len(list(csv.DictReader(open(sys.argv[1], newline="")))))' "$B/k.csv" 2>/dev/null || echo 0)
done
kids=$(ps -o pid= --ppid $bp 2>/dev/null)
kill -9 $bp 2>/dev/null
for k in $kids; do kill -9 "$k" 2>/dev/null; done
wait $bp 2>/dev/null
got=$(python3 -c 'import csv,sys; print(len(list(csv.DictReader(open(sys.argv[1], newline="")))))' "$B/k.csv")
[ "$got" -lt 12 ] || fail "the batch ended before it was killed ($got rows)"
run batch "$B/slow.csv" --out "$B/k.csv" --resume --jobs 2
expect_status 0
python3 - "$B/k.csv" <<'EOF' || fail "ids not exactly once"
import csv, sys, collections
c = collections.Counter(r["id"] for r in csv.DictReader(open(sys.argv[1], newline="")))
want = {f"{k}{i}" for k in ("slow", "fast") for i in range(1, 7)}
assert set(c) == want and all(v == 1 for v in c.values()), c
EOF
run batch "$B/slow.csv" --out "$B/k_clean.csv" --jobs 2
[ "$(rows "$B/k.csv")" = "$(rows "$B/k_clean.csv")" ] || fail "rows differ from a clean run"

case_begin "batch: SIGTERM stops the batch cleanly (exit 130), --resume runs the rest"
"$VIBRA" batch "$B/slow.csv" --out "$B/t.csv" --jobs 1 2>"$WORK/term_err" &
bp=$!
n=0
while [ "$n" -lt 1 ] && kill -0 $bp 2>/dev/null; do
  sleep 0.2
  n=$(python3 -c 'import csv,sys; print(len(list(csv.DictReader(open(sys.argv[1], newline="")))))' "$B/t.csv" 2>/dev/null || echo 0)
done
kill -TERM $bp
wait $bp
STATUS=$?
expect_status 130
grep -q "interrupted; [0-9]* tasks not run ('--resume' runs them)" "$WORK/term_err" || fail "no interrupted message: $(cat "$WORK/term_err")"
run batch "$B/slow.csv" --out "$B/t.csv" --resume --jobs 2
expect_status 0
[ "$(rows "$B/t.csv")" = "$(rows "$B/k_clean.csv")" ] || fail "rows differ from a clean run"

case_begin "batch: --progress draws the tasks line on stderr only; --quiet and a pipe none"
run batch "$B/slow.csv" --jobs 2 --progress
expect_status 0
grep -q 'batch: [0-9]*/12 tasks ([0-9]* %), .*/s, [0-9]*:[0-9][0-9] left' "$WORK/stderr" || fail "no progress line: $(head -c 300 "$WORK/stderr")"
grep -q 'tasks (' "$WORK/stdout" && fail "progress on stdout"
[ "$(python3 -c 'import csv,sys; print(len(list(csv.DictReader(open(sys.argv[1], newline="")))))' "$WORK/stdout")" = 12 ] || fail "want 12 rows on stdout"
run batch "$B/m.csv" --quiet
grep -q 'tasks (' "$WORK/stderr" && fail "progress with --quiet"
:

# ---- studies ----
cat >"$B/chain.tmpl.yaml" <<'EOF'
# two-dof chain with a sampled first mass and first spring
name: chain
masses:
  - {dof: x1, m: ${m1}}
  - {dof: x2, m: 1.0}
springs:
  - {between: [ground, x1], k: ${k1}}
  - {between: [x1, x2], k: 100.0}
  - {between: [x2, ground], k: 100.0}
EOF

case_begin "batch: grid study: one task per point, quantities equal a direct run"
cat >"$B/grid.yaml" <<'EOF'
study:
  id: g
  command: modes
  template: chain.tmpl.yaml
  parameters:
    k1: {min: 50, max: 150, n: 3}
    m1: {values: [1, 2.385]}
  sampling: grid
  collect: {f1_hz: "modes[0].freq_hz", f2_hz: "modes[1].freq_hz"}
EOF
run batch "$B/grid.yaml" --out "$B/grid.csv"
expect_status 0
expect_stderr_has "6 of 6 tasks run.*6 ok"
head -1 "$B/grid.csv" | grep -q '^id,command,input,status,exit_code,message,seconds,k1,m1,f1_hz,f2_hz,output$' || fail "header"
[ "$(field "$B/grid.csv" g-2 k1)" = 100 ] && [ "$(field "$B/grid.csv" g-2 m1)" = 1 ] || fail "g-2 is (k1 100, m1 1)"
expect_near "$(field "$B/grid.csv" g-5 m1)" 2.385 1e-16 "g-5 m1"
expect_near "$(field "$B/grid.csv" g-2 f1_hz)" 1.5915494309189535 1e-15 "f1 of k1 = 100, m1 = 1 (closed form 10 rad/s)"
sed 's/\${m1}/2.385/; s/\${k1}/150/' "$B/chain.tmpl.yaml" >"$B/direct.yaml"
"$VIBRA" modes "$B/direct.yaml" --format json >"$WORK/stdout"
expect_number freq_hz "$(field "$B/grid.csv" g-5 f2_hz)" 0 2
ls -a "$B" | grep -q '^\.chain' && fail "a study model file was left behind"
:

case_begin "batch: LHS study: seeded (same samples twice), one sample per stratum, in range"
cat >"$B/lhs.yaml" <<'EOF'
study:
  id: h
  command: modes
  template: chain.tmpl.yaml
  parameters:
    k1: {min: 80, max: 120}
    m1: {min: 0.5, max: 1.5}
  sampling: lhs
  samples: 8
  seed: 2385
  collect: {f1_hz: "modes[0].freq_hz"}
EOF
run batch "$B/lhs.yaml" --out "$B/lhs1.csv" --jobs 2
expect_status 0
run batch "$B/lhs.yaml" --out "$B/lhs2.csv" --jobs 1
[ "$(rows "$B/lhs1.csv")" = "$(rows "$B/lhs2.csv")" ] || fail "the same seed gave other samples"
python3 - "$B/lhs1.csv" <<'EOF' || fail "LHS strata"
import csv, sys, math
rs = list(csv.DictReader(open(sys.argv[1], newline="")))
assert len(rs) == 8
for name, lo, hi in (("k1", 80, 120), ("m1", 0.5, 1.5)):
    strata = sorted(int((float(r[name]) - lo) / (hi - lo) * 8) for r in rs)
    assert strata == list(range(8)), (name, strata)
for r in rs:  # f1 of the sample against the 2x2 closed form
    k1, m1 = float(r["k1"]), float(r["m1"])
    a, b, c = m1, -(m1 * 200 + (k1 + 100)), (k1 + 100) * 200 - 100 * 100
    w2 = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)
    assert abs(float(r["f1_hz"]) - math.sqrt(w2) / (2 * math.pi)) < 1e-12 * float(r["f1_hz"]), r
EOF
sed 's/seed: 2385/seed: 2386/' "$B/lhs.yaml" >"$B/lhs3.yaml"
run batch "$B/lhs3.yaml" --out "$B/lhs3.csv"
[ "$(field "$B/lhs1.csv" h-0 k1)" != "$(field "$B/lhs3.csv" h-0 k1)" ] || fail "another seed gave the same sample"

case_begin "batch: Monte Carlo study and a bad collect path"
cat >"$B/mc.yaml" <<'EOF'
study:
  id: mc
  command: modes
  template: chain.tmpl.yaml
  parameters: {k1: {min: 80, max: 120}, m1: {min: 0.5, max: 1.5}}
  sampling: monte-carlo
  samples: 3
  seed: 7
  collect: {f9: "modes[9].freq_hz"}
EOF
run batch "$B/mc.yaml" --out "$B/mc.jsonl"
expect_status 0
python3 - "$B/mc.jsonl" <<'EOF' || fail "mc rows"
import json, sys
rs = [json.loads(l) for l in open(sys.argv[1])]
assert len(rs) == 3
for r in rs:
    assert r["status"] == "bad_input" and "modes[9].freq_hz" in r["message"] and r["f9"] is None, r
    assert 80 <= r["k1"] < 120 and 0.5 <= r["m1"] < 1.5, r
EOF

case_begin "batch: study errors name the line and key"
printf 'study:\n  id: s\n  command: modes\n  template: chain.tmpl.yaml\n  parameters: {k1: {min: 1, max: 2}}\n  sampling: lhs\n' >"$B/se1.yaml"
run batch "$B/se1.yaml"
expect_status 2
expect_stderr_has "se1.yaml' line 2.*samples"
printf 'study:\n  id: s\n  command: modes\n  template: chain.tmpl.yaml\n  parameters: {k1: {min: 1, max: 2, n: 2}}\n  sampling: grid\n  colect: {}\n' >"$B/se2.yaml"
run batch "$B/se2.yaml"
expect_status 2
expect_stderr_has "unknown key 'colect' (did you mean 'collect'?)"
printf 'study:\n  id: s\n  command: modes\n  template: chain.tmpl.yaml\n  parameters: {k1: {min: 3, max: 2, n: 2}}\n' >"$B/se3.yaml"
run batch "$B/se3.yaml"
expect_status 2
expect_stderr_has "line 5.*parameters.k1.*max must be greater than min"

case_begin "batch: a template placeholder that names no parameter is a bad_input row"
printf 'study:\n  id: s\n  command: modes\n  template: chain.tmpl.yaml\n  parameters: {k1: {min: 50, max: 60, n: 2}}\n' >"$B/se4.yaml"
run batch "$B/se4.yaml"
expect_status 0
expect_stdout_has "bad_input,2,template .*'\${m1}' names no parameter"
