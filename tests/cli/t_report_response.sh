# vibra report: the frequency-response section always, the time-response section
# for models with loads (issue 4). Skipped when vibra is built without PLplot.
if "$VIBRA" report "$SRC/examples/sdof.yaml" -o "$WORK/probe.html" 2>&1 | grep -q 'without PLplot'; then
  case_begin "report sections need PLplot (skipped)"
else
  case_begin "report: a model with loads gets frequency- and time-response sections"
  run report "$SRC/examples/three-storey-loads.yaml" -o "$WORK/r.html"
  expect_status 0
  grep -q 'Frequency response' "$WORK/r.html" || fail "no frequency-response section"
  grep -q 'Time response' "$WORK/r.html" || fail "no time-response section"
  grep -q 'Peak response of every DOF' "$WORK/r.html" || fail "no peak table"
  if grep -qi '>nan<\|>inf<' "$WORK/r.html"; then fail "NaN or Inf in the report"; fi

  case_begin "report: a model without loads has no time-response section"
  run report "$SRC/examples/three-storey.yaml" -o "$WORK/r2.html"
  expect_status 0
  grep -q 'Frequency response' "$WORK/r2.html" || fail "no frequency-response section"
  if grep -q 'Time response' "$WORK/r2.html"; then fail "unexpected time-response section"; fi

  case_begin "report: a bad load file exits 2 and writes nothing"
  write_file bad.yaml <<'EOF2'
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
loads:
  - {dof: y, step: {amplitude: 1}}
EOF2
  run report "$WORK/bad.yaml" -o "$WORK/r3.html"
  expect_status 2
  [ ! -e "$WORK/r3.html" ] || fail "a report was written"
fi
