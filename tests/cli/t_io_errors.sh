# Output that cannot be written (issue 9): a full disk (/dev/full, a file-size
# limit), a closed stdout. Every case exits 3 with one error line and leaves
# no partial or temporary file.

# run_to TARGET ARGS...: vibra ARGS with stdout sent to TARGET ("closed" closes it).
run_to() {
  t=$1; shift
  if [ "$t" = closed ]; then
    "$VIBRA" "$@" >&- 2>"$WORK/stderr"
  else
    "$VIBRA" "$@" >"$t" 2>"$WORK/stderr"
  fi
  STATUS=$?
}
# expect_io_failure: exit 3 and one "vibra: error:" line naming the failure.
expect_io_failure() {
  expect_status 3
  expect_stderr_one_line
  expect_stderr_has '^vibra: error: .*\(failed\|wrote nothing\)'
}
# expect_dir_empty DIR: nothing left there, temporary files included.
expect_dir_empty() {
  left=$(ls -A "$1")
  [ -z "$left" ] || fail "left in $1: $left"
}
E="$SRC/examples"
awk 'BEGIN { print "time_s,acc"; for (i = 0; i < 4096; i++)
  printf "%.6f,%.9g\n", i / 1000, sin(2 * 3.14159265358979 * 50 * i / 1000) }' >"$WORK/sine.csv"

case_begin "stdout on a full disk: exit 3 for every format"
for f in table csv json; do
  run_to /dev/full modes "$E/three-storey.yaml" --format "$f"
  expect_io_failure
done
expect_stderr_has 'No space left on device'

case_begin "stdout closed: exit 3"
run_to closed modes "$E/three-storey.yaml"
expect_io_failure

case_begin "stdout full or closed, other commands"
for t in /dev/full closed; do
  run_to "$t" frf "$E/sdof-forced.yaml" --input x --output x --points 50
  expect_io_failure
  run_to "$t" rsa "$E/three-storey.yaml" --spectrum "$E/design-spectrum.csv" --format json
  expect_io_failure
  run_to "$t" gm "$WORK/sine.csv" --units g
  expect_io_failure
  run_to "$t" spectrum "$WORK/sine.csv" --nfft 256 --format json
  expect_io_failure
  run_to "$t" simulate "$E/sdof-forced.yaml" --duration 1 --dt 0.01
  expect_io_failure
done

case_begin "stdout closed does not matter when the result goes to a file"
mkdir "$WORK/ok"
run_to closed frf "$E/sdof-forced.yaml" --input x --output x --points 9 --write "$WORK/ok/h.csv"
expect_status 0
run frf "$E/sdof-forced.yaml" --input x --output x --points 9
cmp -s "$WORK/stdout" "$WORK/ok/h.csv" || fail "h.csv differs from the output to stdout"

case_begin "-o /dev/full: exit 3"
run frf "$E/sdof-forced.yaml" --input x --output x --points 50 --write /dev/full
expect_io_failure
run spectrum "$WORK/sine.csv" --nfft 256 --output /dev/full
expect_io_failure
run report "$E/sdof.yaml" -o /dev/full
expect_io_failure
expect_stderr_has "'/dev/full'"
run simulate "$E/sdof-forced.yaml" --duration 1 --dt 0.01 --write /dev/full
expect_io_failure

case_begin "--plot onto a full device: exit 3"
mkdir "$WORK/dev"
ln -s /dev/full "$WORK/dev/full.svg"
run modes "$E/two-dof.yaml" --plot "$WORK/dev/full.svg"
expect_io_failure

# A file-size limit makes write(2) fail with EFBIG on a regular file (SIGXFSZ
# ignored), as a full disk would: the temporary file is removed, nothing appears.
case_begin "disk full while writing a regular file: no partial or temporary file"
mkdir "$WORK/lim"
for args in "frf $E/sdof-forced.yaml --input x --output x --points 5000 --write $WORK/lim/h.csv" \
            "modes $E/two-dof.yaml --plot $WORK/lim/m.png" \
            "spectrum $WORK/sine.csv --nfft 256 --format json --output $WORK/lim/s.json" \
            "simulate $E/sdof-forced.yaml --duration 10 --dt 0.001 --write $WORK/lim/x.csv" \
            "report $E/sdof.yaml -o $WORK/lim/r.html"; do
  # shellcheck disable=SC2086
  (trap '' XFSZ; ulimit -f 2; exec "$VIBRA" $args) >/dev/null 2>"$WORK/stderr"
  STATUS=$?
  expect_io_failure
  expect_dir_empty "$WORK/lim"
done
