# vibra frf: peaks, transmissibility, formats and bad ranges.
# csv_cell ROW COL: field COL of data row ROW (1-based, after the header) of stdout.
csv_cell() { grep -v '^#' "$WORK/stdout" | sed -n "$(($1 + 1))p" | cut -d, -f"$2"; }
expect_cell() { # expect_cell ROW COL WANT RTOL
  got=$(csv_cell "$1" "$2")
  awk -v g="$got" -v w="$3" -v r="$4" 'BEGIN { d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w;
      exit !(g != "" && d <= r * a) }' || fail "row $1 col $2 = '$got', want $3 (rtol $4)"
}

case_begin "frf: SDOF peak (zeta 0.1) at wn sqrt(1-2z^2), height 1/(2 k z sqrt(1-z^2))"
run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --peaks --points 9
expect_status 0
expect_stdout_has '^peak,freq_hz,amplitude'
expect_cell 1 2 0.31511071065499 1e-7   # a maximum is located to ~sqrt(eps)
expect_cell 1 3 0.25125945 1e-7

case_begin "frf: transmissibility is 1 at r = sqrt(2)"
run frf "$SRC/examples/sdof-forced.yaml" --output x --quantity transmissibility \
  --from-hz 0.45015816 --to-hz 0.46 --points 2 --no-refine
expect_status 0
expect_stdout_has '^freq_hz,re,im,abs,phase_deg'
expect_stdout_has '# abs in 1'
expect_cell 1 4 1 1e-7

case_begin "frf: json carries the unit and the peaks"
run frf "$SRC/examples/three-storey-loads.yaml" --input floor1 --output floor3 --format json \
  --method modal
expect_status 0
expect_stdout_has '"unit": "m/N"'
expect_stdout_has '"peaks"'
if [ -x /usr/bin/python3 ]; then # JSON validity (python3 may be absent)
  /usr/bin/python3 -c 'import json, sys; d = json.load(sys.stdin); assert len(d["abs"]) == d["points"]' \
    <"$WORK/stdout" || fail "invalid JSON"
fi

case_begin "frf: --write puts the result in a file, nothing on stdout"
run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --write "$WORK/h.csv"
expect_status 0
expect_stdout_empty
grep -q '^freq_hz,re,im,abs,phase_deg' "$WORK/h.csv" || fail "no header in the file"

case_begin "frf: A >= B exits 2"
run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --from-hz 5 --to-hz 1
expect_status 2
expect_stdout_empty
expect_stderr_one_line

case_begin "frf: A < 0 exits 2"
run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --from-hz -1 --to-hz 1
expect_status 2
expect_stdout_empty

case_begin "frf: unknown DOF exits 2"
run frf "$SRC/examples/sdof-forced.yaml" --input nowhere --output x
expect_status 2
expect_stdout_empty
expect_stderr_has "unknown DOF 'nowhere'"

case_begin "frf: --plot draws a Bode plot, a bad extension exits 2"
run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --plot "$WORK/bode.svg"
if grep -q "PLplot" "$WORK/stderr"; then
  expect_status 2
else
  expect_status 0
  grep -q '<svg' "$WORK/bode.svg" || fail "no SVG written"
  run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --plot "$WORK/bode.txt"
  expect_status 2
  expect_stdout_empty
fi

case_begin "frf: --write to a device writes through it and leaves it a device (issue 4)"
if [ -c /dev/null ]; then
  run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --write /dev/null
  expect_status 0
  [ -c /dev/null ] || fail "/dev/null is no longer a character device"
fi
