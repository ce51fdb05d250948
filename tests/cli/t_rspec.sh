# vibra rspec and vibra gm: synthetic records, errors; Chopra's El Centro value when refdata is present.

# A 2.385 m/s2 sine at 1.7 Hz rising over 40 cycles (see tests/test_rspec.c): SD at T = 1 s,
# 5 % = A/w^2 / sqrt((1-r^2)^2 + (2 zeta r)^2) with r = 1.7.
awk 'BEGIN { print "time,acc (m/s^2)"; pi = 3.14159265358979; f = 1.7; dt = 1 / (200 * f);
  for (i = 0; i < 160 * 200; i++) { t = i * dt; ramp = t * f < 40 ? 0.5 - 0.5 * cos(pi * t * f / 40) : 1;
  printf "%.10g,%.10g\n", t, 2.385 * ramp * sin(2 * pi * f * t) } }' >"$WORK/sine.csv"
want=$(awk 'BEGIN { pi = 3.14159265358979; w = 2 * pi; r = 1.7; print 2.385 / (w * w) / sqrt((1 - r * r)^2 + (0.1 * r)^2) }')

case_begin "rspec: steady-state SD of a sine record"
run rspec "$WORK/sine.csv" --periods 1:2:2 --damping 0.05
expect_status 0
expect_stdout_has '^damping,period_s,freq_hz,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2'
expect_stdout_has "^# record .*units in file m/s2"
expect_near "$(csv_field 1 4)" "$want" 2e-3 sd_m

case_begin "rspec: json has the spectra and the units"
run rspec "$WORK/sine.csv" --periods 1:2:2 --damping 0.02,0.05 --format json
expect_status 0
expect_stdout_has '"units_in_file": "m/s2"'
expect_number damping 0.05 1e-15 2

case_begin "rspec: periods file"
printf '0.5\n1.0\n' >"$WORK/periods.txt"
run rspec "$WORK/sine.csv" --periods-file "$WORK/periods.txt"
expect_status 0
[ "$(grep -vc '^#' "$WORK/stdout")" -eq 3 ] || fail "want a header and 2 rows"

case_begin "rspec: no units in the file is a usage error"
printf '0 0.1\n0.01 0.2\n0.02 0.1\n' >"$WORK/nounits.txt"
run rspec "$WORK/nounits.txt"
expect_status 2
expect_stdout_empty
expect_stderr_one_line
expect_stderr_has "nounits.txt.*--units"
run rspec "$WORK/nounits.txt" --units gal
expect_status 0

case_begin "rspec: truncated AT2 names the line"
printf 'T\nx\nACCELERATION IN UNITS OF G\nNPTS=  6, DT= .01 SEC\n1 2 3\n4 5\n' >"$WORK/cut.at2"
run rspec "$WORK/cut.at2"
expect_status 2
expect_stdout_empty
expect_stderr_has "cut.at2' line 6: truncated"

case_begin "rspec: missing file exits 3, bad damping 2"
run rspec "$WORK/none.at2"
expect_status 3
run rspec "$WORK/sine.csv" --damping 0.05,x
expect_status 2
run rspec "$WORK/sine.csv" --damping 1.5
expect_status 2
expect_stdout_empty

case_begin "rspec: --quantities psa computes and prints PSA only (issue 9)"
run rspec "$WORK/sine.csv" --periods 1:2:2 --damping 0.05
cp "$WORK/stdout" "$WORK/all.csv"
run rspec "$WORK/sine.csv" --periods 1:2:2 --damping 0.05 --quantities psa
expect_status 0
expect_stdout_has '^damping,period_s,freq_hz,psa_m_s2$'
expect_near "$(csv_field 1 4)" "$(grep -v '^#' "$WORK/all.csv" | sed -n 2p | cut -d, -f8)" 0 psa_m_s2
run rspec "$WORK/sine.csv" --periods 1:2:2 --quantities sd,t_sd --format json
expect_status 0
expect_stdout_has '"t_sd_s"'
grep -q '"sv_m_s"' "$WORK/stdout" && fail "json has sv_m_s, not asked for"

case_begin "rspec: bad --quantities, and --plot without psa, are usage errors"
run rspec "$WORK/sine.csv" --quantities psa,pga
expect_status 2
expect_stdout_empty
expect_stderr_has "'pga' is not one of"
run rspec "$WORK/sine.csv" --quantities sd --plot "$WORK/q.svg"
expect_status 2
expect_stdout_empty

case_begin "rspec: VIBRA_ISA forces a kernel copy with the same output; a bad one warns and falls back"
run rspec "$WORK/sine.csv" --periods 0.1:3:40 --damping 0.02,0.05
cp "$WORK/stdout" "$WORK/auto.csv"
for isa in generic baseline avx2 avx512 sse9; do
  export VIBRA_ISA=$isa
  run rspec "$WORK/sine.csv" --periods 0.1:3:40 --damping 0.02,0.05
  unset VIBRA_ISA
  expect_status 0
  cmp -s "$WORK/stdout" "$WORK/auto.csv" || fail "VIBRA_ISA=$isa changed the output"
  if [ -s "$WORK/stderr" ]; then expect_stderr_has "warning: VIBRA_ISA=$isa"; fi
done
expect_stderr_has "warning: VIBRA_ISA=sse9: not one of"

case_begin "gm: sine PGA and json"
run gm "$WORK/sine.csv" --format json
expect_status 0
expect_number pga_m_s2 2.385 1e-6
expect_stdout_has '"baseline": "quadratic'

case_begin "gm: table"
run gm "$WORK/sine.csv"
expect_status 0
expect_stdout_has 'Arias intensity'
expect_stdout_has 'samples (rectangle rule'

case_begin "gm issue 9: sample sums by default, the linear interpolant on request"
run gm "$WORK/sine.csv" --format json
expect_stdout_has '"integration": "samples"'
run gm "$WORK/sine.csv" --format json --integration linear
expect_status 0
expect_stdout_has '"integration": "linear"'
run gm "$WORK/sine.csv" --integration simpson
expect_status 2

if [ -r "${VIBRA_REFDATA:-$SRC/../shared/refdata}/opensees/elCentro.at2" ]; then
  R=${VIBRA_REFDATA:-$SRC/../shared/refdata}
  case_begin "rspec: Chopra El Centro D(2 s, 2 %) = 7.47 in (g = 386.4 in/s2)"
  run rspec "$R/opensees/elCentro.at2" --periods 2:3:2 --damping 0.02
  expect_status 0
  expect_near "$(csv_field 1 4)" "$(awk 'BEGIN { print 7.47 / 386.4 * 9.80665 }')" 5e-3 sd_m
  case_begin "every refdata AT2 file gives a spectrum"
  for f in "$R"/*/*.[Aa][Tt]2; do
    run rspec "$f" --periods 0.1:1:3; expect_status 0
  done
fi

case_begin "rspec: --plot and --tripartite write SVG files (or say plots are not built)"
run rspec "$WORK/sine.csv" --periods 0.1:3:30 --damping 0.02,0.05 --plot "$WORK/psa.svg" --tripartite "$WORK/tri.svg"
if grep -q 'built without PLplot' "$WORK/stderr"; then expect_status 2; else
expect_status 0
grep -q '<svg' "$WORK/psa.svg" || fail "no psa.svg"
grep -q '<svg' "$WORK/tri.svg" || fail "no tri.svg"
run rspec "$WORK/sine.csv" --plot "$WORK/psa.bmp"
expect_status 2
expect_stdout_empty
[ ! -e "$WORK/psa.bmp" ] || fail "a file was left behind"
fi
