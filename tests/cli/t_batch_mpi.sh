# vibra batch under mpirun: -n 2 and -n 3 --oversubscribe give the rows of the single-machine
# run; a worker rank killed mid-batch under `mpirun --enable-recovery` has its unfinished tasks
# re-run by the surviving ranks in the same job (complete output, every id exactly once); under
# plain mpirun (which ends the job) --resume completes the output.
# Skipped (with a line saying so) when mpirun is absent or vibra was built without MPI.

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader OMPI_MCA_mpi_warn_on_fork=0 OMPI_MCA_rmaps_base_oversubscribe=1

# mpi ARGS...: mpirun with a time limit. Leak detection is off for the ranks: OpenMPI's
# components are dlopen'ed and closed again, so LeakSanitizer reports what they keep at
# exit as "<unknown module>", which no suppression can name; the ASan build still checks
# every memory access of the MPI path, and the single-machine runs here keep leak checks.
mpi() { ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" timeout 120 mpirun "$@"; }

B=$WORK/mpi
mkdir -p "$B"
cp "$SRC/examples/two-dof.yaml" "$SRC/examples/sdof-forced.yaml" "$B/"
awk 'BEGIN { print "time,acc (m/s^2)"; pi = 3.14159265358979; dt = 0.005;
  for (i = 0; i < 4000; i++) { t = i * dt; printf "%.10g,%.10g\n", t, 2.385 * sin(2 * pi * 1.7 * t) * exp(-0.1 * t) } }' >"$B/rec.csv"
{
  echo "id,command,input,options"
  for i in 1 2 3 4 5 6 7 8; do
    echo "rs$i,rspec,rec.csv,--periods 0.1:$i:10 --damping 0.05"
    echo "md$i,modes,two-dof.yaml,--format json"
  done
  echo "sl1,simulate,sdof-forced.yaml,--duration 60 --dt 0.001 --write /dev/null"
  echo "bad,nosuch,rec.csv,"
} >"$B/m.csv"

rows() {
  python3 - "$1" <<'EOF'
import csv, json, sys
for r in sorted(csv.DictReader(open(sys.argv[1], newline="")), key=lambda r: r["id"]):
    r.pop("seconds")
    print(json.dumps(r, sort_keys=True))
EOF
}

skip=""
command -v mpirun >/dev/null 2>&1 || skip="mpirun is not installed"
if [ -z "$skip" ]; then
  mpi -n 2 "$VIBRA" batch "$B/m.csv" --out "$B/probe.csv" --jobs 1 >"$WORK/stdout" 2>"$WORK/stderr"
  grep -q "built without MPI" "$WORK/stderr" && skip="vibra was built without MPI"
fi

if [ -n "$skip" ]; then
  echo "skip t_batch_mpi.sh: $skip"
else
  case_begin "batch mpi: the single-machine rows"
  run batch "$B/m.csv" --out "$B/one.csv" --jobs 2
  expect_status 0
  expect_stderr_has "18 of 18 tasks run.*17 ok, 1 bad_input"

  case_begin "batch mpi: mpirun -n 2 gives the same rows"
  [ -s "$B/probe.csv" ] || fail "no output: $(head -c 300 "$WORK/stderr")"
  [ "$(rows "$B/probe.csv")" = "$(rows "$B/one.csv")" ] || fail "rows differ from the single-machine run"

  case_begin "batch mpi: mpirun -n 3 --oversubscribe, 2 threads a rank, gives the same rows"
  mpi -n 3 --oversubscribe "$VIBRA" batch "$B/m.csv" --out "$B/three.csv" --jobs 2 \
    >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  expect_status 0
  expect_stderr_has "18 of 18 tasks run"
  [ "$(rows "$B/three.csv")" = "$(rows "$B/one.csv")" ] || fail "rows differ from the single-machine run"

  # once RESULTS: its rows equal the single-machine run's, each id exactly once
  once() {
    python3 - "$1" <<'EOF' || fail "ids not exactly once"
import csv, sys, collections
c = collections.Counter(r["id"] for r in csv.DictReader(open(sys.argv[1], newline="")))
assert len(c) == 18 and all(v == 1 for v in c.values()), c
EOF
    [ "$(rows "$1")" = "$(rows "$B/one.csv")" ] || fail "rows differ from the single-machine run"
  }

  # The killed-rank cases run every task in a process of its own (--fresh, a few ms a
  # task) so that each rank holds tasks when it dies; with the long-lived workers these
  # tasks take about a millisecond and rank 0 could run them all before the others start.
  case_begin "batch mpi: rank 1 of 3 killed mid-batch, --enable-recovery: the others re-run its task"
  VIBRA_BATCH_TEST_DIE_AFTER=2:1 VIBRA_BATCH_RANK_TIMEOUT=2 mpi -n 3 --oversubscribe \
    --enable-recovery "$VIBRA" batch "$B/m.csv" --out "$B/rec1.csv" --jobs 1 --fresh \
    >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  expect_status 0
  expect_stderr_has "rank 1 sent nothing for .* s: taken for dead; its 1 unfinished task runs on the other ranks"
  expect_stderr_has "18 of 18 tasks run"
  grep -q "rank 2 .*taken for dead" "$WORK/stderr" && fail "rank 2 was alive"
  once "$B/rec1.csv"

  case_begin "batch mpi: both workers of 3 killed, --enable-recovery: rank 0 finishes alone"
  VIBRA_BATCH_TEST_DIE_AFTER=2 VIBRA_BATCH_RANK_TIMEOUT=2 mpi -n 3 --oversubscribe \
    --enable-recovery "$VIBRA" batch "$B/m.csv" --out "$B/rec2.csv" --jobs 1 --fresh \
    >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  expect_status 0
  [ "$(grep -c "taken for dead" "$WORK/stderr")" -eq 2 ] || fail "want two dead ranks"
  expect_stderr_has "18 of 18 tasks run"
  once "$B/rec2.csv"

  case_begin "batch mpi: -n 2, 2 threads a rank, the worker killed, recovery set by the environment"
  OMPI_MCA_orte_enable_recovery=1 VIBRA_BATCH_TEST_DIE_AFTER=1 VIBRA_BATCH_RANK_TIMEOUT=2 \
    mpi -n 2 "$VIBRA" batch "$B/m.csv" --out "$B/rec3.csv" --jobs 2 --fresh >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  expect_status 0
  expect_stderr_has "rank 1 sent nothing for .* taken for dead; its 2 unfinished tasks run"
  once "$B/rec3.csv"

  case_begin "batch mpi: a rank killed under plain mpirun ends the job; --resume: every id exactly once"
  VIBRA_BATCH_TEST_DIE_AFTER=2 mpi -n 3 --oversubscribe "$VIBRA" batch "$B/m.csv" \
    --out "$B/killed.csv" --jobs 1 --fresh >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  [ "$STATUS" -ne 0 ] || fail "mpirun should report the killed rank"
  n=$(python3 -c 'import csv,sys; print(len(list(csv.DictReader(open(sys.argv[1], newline="")))))' "$B/killed.csv")
  [ "$n" -lt 18 ] || fail "every task finished although a rank was killed ($n rows)"
  expect_stderr_has "unless started with --enable-recovery): the rows finished are in the results, and --resume runs the rest"
  run batch "$B/m.csv" --out "$B/killed.csv" --resume --jobs 2
  expect_status 0
  expect_stderr_has "already in the results, skipped"
  once "$B/killed.csv"

  case_begin "batch mpi: --resume under mpirun completes a partial output"
  head -5 "$B/one.csv" >"$B/part.csv"
  mpi -n 2 "$VIBRA" batch "$B/m.csv" --out "$B/part.csv" --resume --jobs 1 \
    >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  expect_status 0
  [ "$(rows "$B/part.csv")" = "$(rows "$B/one.csv")" ] || fail "rows differ"

  case_begin "batch mpi: a bad manifest stops every rank with exit 2"
  printf 'id,command,input,options\na,gm,rec.csv,\na,gm,rec.csv,\n' >"$B/dup.csv"
  mpi -n 2 "$VIBRA" batch "$B/dup.csv" --out "$B/dup.out.csv" >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  [ "$STATUS" -ne 0 ] || fail "want a failure"
  expect_stderr_has "duplicate task id 'a'"
  [ "$(grep -c "duplicate task id" "$WORK/stderr")" -eq 1 ] || fail "only rank 0 should report"
fi
