# vibra report --spectrum: the response-spectrum section (issue 5); a bad
# spectrum file and --spectrum with a signal are errors. Skipped without PLplot.
if "$VIBRA" report "$SRC/examples/sdof.yaml" -o "$WORK/probe.html" 2>&1 | grep -q 'without PLplot'; then
  case_begin "report --spectrum needs PLplot (skipped)"
else
  case_begin "report --spectrum: a response-spectrum section with the rsa base shear"
  printf '# flat\nperiod_s,psa_m_s2\n0.01,2.385\n10,2.385\n' >"$WORK/flat.csv"
  run report "$SRC/examples/three-storey.yaml" --spectrum "$WORK/flat.csv" --combine srss \
    --damping 0.05 -o "$WORK/rsa.html"
  expect_status 0
  expect_stdout_empty
  grep -q '>Response-spectrum analysis</h2>' "$WORK/rsa.html" || fail "no response-spectrum section"
  grep -q '<dd>SRSS' "$WORK/rsa.html" || fail "combination rule not stated"
  grep -q '<dt>base shear</dt><dd>1.013×10⁶ N</dd>' "$WORK/rsa.html" ||
    fail "base shear of 'vibra rsa' (1.01315e+06 N) not in the report"
  if grep -qi '>nan<\|>inf<' "$WORK/rsa.html"; then fail "NaN or Inf in the report"; fi

  case_begin "report --spectrum: the example design spectrum works"
  run report "$SRC/examples/three-storey.yaml" --spectrum "$SRC/examples/design-spectrum.csv" \
    -o "$WORK/rsa2.html"
  expect_status 0
  grep -q '<dd>CQC' "$WORK/rsa2.html" || fail "CQC is the default"

  case_begin "report --spectrum: a bad spectrum file exits 2 naming file and line, no output"
  printf 'period_s,psa_m_s2\n0.01,2\n0.5,abc\n' >"$WORK/bad.csv"
  run report "$SRC/examples/three-storey.yaml" --spectrum "$WORK/bad.csv" -o "$WORK/bad.html"
  expect_status 2
  expect_stdout_empty
  expect_stderr_has "bad.csv' line 3"
  [ ! -e "$WORK/bad.html" ] || fail "a report was written"

  case_begin "report --spectrum: a spectrum not covering the modes exits 2 naming the file"
  printf 'period_s,psa_m_s2\n1,2\n2,2\n' >"$WORK/short.csv"
  run report "$SRC/examples/three-storey.yaml" --spectrum "$WORK/short.csv" -o "$WORK/s.html"
  expect_status 2
  expect_stderr_has "short.csv"
  [ ! -e "$WORK/s.html" ] || fail "a report was written"
fi

case_begin "report --spectrum with a signal file, or --combine alone, is a usage error"
printf 't,a\n0,1\n0.1,2\n' >"$WORK/sig.csv"
run report "$WORK/sig.csv" --spectrum "$WORK/flat.csv" -o "$WORK/sig.html"
expect_status 2
expect_stderr_has "need a MODEL file"
run report "$SRC/examples/three-storey.yaml" --combine abs -o "$WORK/c.html"
expect_status 2
expect_stderr_has "need --spectrum"
