# Progress lines of long commands (cli/progress_line.h, issue 15): only on stderr,
# only when stderr is a terminal unless --progress, never with --quiet; stdout is
# byte-identical with and without them.
SIM="$SRC/examples/sdof.yaml --duration 20 --dt 1e-4"

case_begin "simulate --progress: progress on stderr, stdout unchanged"
# shellcheck disable=SC2086
run simulate $SIM --progress
expect_status 0
cp "$WORK/stdout" "$WORK/with.csv"
expect_stderr_has '^simulate: [0-9]*/200000 steps ([0-9]* %), .*/s, .* left$'
grep -q 'steps (' "$WORK/with.csv" && fail "progress text on stdout"
# shellcheck disable=SC2086
run simulate $SIM
expect_status 0
cmp -s "$WORK/stdout" "$WORK/with.csv" || fail "stdout differs with --progress"
[ -s "$WORK/stderr" ] && fail "stderr not a terminal, no --progress: stderr has $(head -c 200 "$WORK/stderr")"

case_begin "--quiet wins: no progress even when forced"
# shellcheck disable=SC2086
run simulate $SIM --progress --quiet
expect_status 0
[ -s "$WORK/stderr" ] && fail "stderr with --quiet: $(head -c 200 "$WORK/stderr")"
cmp -s "$WORK/stdout" "$WORK/with.csv" || fail "stdout differs with --quiet"

case_begin "sweep and hbm report runs and branch points"
run sweep "$SRC/examples/qzs-sweep.yaml" --range 0.8:1.2 --points 4 --settle-periods 20 --record-periods 2 --progress
expect_status 0
expect_stderr_has '^sweep: [0-9]/4 runs'
grep -q 'runs (' "$WORK/stdout" && fail "progress text on stdout"
run hbm "$SRC/examples/qzs-hbm.yaml" --progress
expect_status 0
expect_stderr_has '^hbm: [0-9]* points'

case_begin "nonlinear simulate reports simulated time, stdout unchanged"
run simulate "$SRC/examples/duffing.yaml" --duration 200 --dt 0.01 --progress
expect_status 0
expect_stderr_has '^simulate: 200/200 s (100 %), .*/s, 0:00 left$'
cp "$WORK/stdout" "$WORK/nl_with.csv"
run simulate "$SRC/examples/duffing.yaml" --duration 200 --dt 0.01
expect_status 0
cmp -s "$WORK/stdout" "$WORK/nl_with.csv" || fail "stdout differs with --progress"

case_begin "a terminal gets the line redrawn in place and cleared"
# script(1) (util-linux) runs the command on a pseudo-terminal; skipped without it.
if command -v script >/dev/null 2>&1 &&
   script -qec "true" /dev/null >/dev/null 2>&1 </dev/null; then
  script -qec "'$VIBRA' simulate $SIM >'$WORK/tty.csv'" "$WORK/typescript" \
    >/dev/null 2>&1 </dev/null || fail "simulate on a terminal failed"
  grep -q 'simulate: .*steps' "$WORK/typescript" || fail "no progress line on the terminal"
  tr '\r' '\n' <"$WORK/typescript" | grep -q '^ \{79\}$' || fail "the line is not cleared"
  cmp -s "$WORK/tty.csv" "$WORK/with.csv" || fail "stdout differs on a terminal"
  script -qec "'$VIBRA' simulate $SIM --quiet >'$WORK/tty.csv'" "$WORK/typescript" \
    >/dev/null 2>&1 </dev/null
  grep -q 'simulate:' "$WORK/typescript" && fail "--quiet on a terminal still shows progress"
else
  echo "skip: no script(1) or no pseudo-terminal"
fi
