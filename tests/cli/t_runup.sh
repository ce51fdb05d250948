# vibra runup: order tracking of the synthetic coast-down (examples/runup), the
# speed sources, figures, report, and bad input as a table.
# The coast-down: 3000 -> 600 rpm in 20 s, 1x = SDOF unbalance response with
# fn = 1800 rpm, zeta = 0.04: peak at 1800 / sqrt(1 - 2 zeta^2) = 1802.89 rpm,
# AF = 12.42 from the closed form's half-power points (~ 1 / (2 zeta) = 12.5), 90 deg phase change between N1, N2.
CD="$SRC/examples/runup/coastdown.csv"

case_begin "coast-down from the tacho: critical speed within 0.5 %, AF, 90 deg"
run runup "$CD" --tacho tacho --orders 1,2 --format json
expect_status 0
expect_number rpm 1802.89 0.005 2
expect_number amplification_factor 12.42 0.04
expect_number phase_change_deg 90 0.05
expect_stdout_has '"phase_convention"'
if grep -qi nan "$WORK/stdout"; then fail "NaN in output"; fi

case_begin "csv: comment lines, then rpm,order_<n>_amplitude,order_<n>_phase_deg"
run runup "$CD" --tacho tacho --orders 1,2
expect_status 0
expect_stdout_has '^# amplitude: peak, mm/s'
expect_stdout_has '^# critical speed (order 1): 18'
expect_stdout_has '^rpm,order_1_amplitude,order_1_phase_deg,order_2_amplitude,order_2_phase_deg,time_s$'
# 2x: 0.5 mm/s lagging 30 deg throughout (noise 0.02 mm/s): first block within 2 %, 3 deg
expect_near "$(csv_field 1 4)" 0.5 0.02 "2x amplitude"
expect_near "$(csv_field 1 5)" 30 0.1 "2x phase"

case_begin "rpm profile instead of the tacho: same critical speed"
awk 'BEGIN { print "time_s,rpm"; for (i = 0; i <= 40; i++) printf "%.2f,%.6f\n", i * 0.5, 3000 - 120 * i * 0.5 }' >"$WORK/profile.csv"
run runup "$CD" --channel vel_mm_s --rpm-profile "$WORK/profile.csv" --format json
expect_status 0
expect_number rpm 1802.89 0.005 2

case_begin "rpm channel: same critical speed"
grep -v '^#' "$CD" | awk -F, 'NR == 1 { print $0 ",rpm"; next } { printf "%s,%.6f\n", $0, 3000 - 120 * $1 }' >"$WORK/withrpm.csv"
run runup "$WORK/withrpm.csv" --channel vel_mm_s --rpm-channel rpm --format json
expect_status 0
expect_number rpm 1802.89 0.005 2

case_begin "figures: tracks, bode, nyquist, waterfall; report"
for k in tracks bode nyquist waterfall; do
  run runup "$CD" --tacho tacho --orders 1,2 --plot "$WORK/$k.svg" --plot-kind $k --output "$WORK/o.csv"
  expect_status 0
  [ -s "$WORK/$k.svg" ] || fail "no $k figure"
done
run runup "$CD" --tacho tacho --plot-data "$WORK/bode.csv" --output "$WORK/o.csv"
expect_status 0
grep -q '^panel,series,label,x,y,z' "$WORK/bode.csv" || fail "no plot data"
run runup "$CD" --tacho tacho --report "$WORK/r.html" --output "$WORK/o.csv"
expect_status 0
grep -q 'Run-up' "$WORK/r.html" || fail "report lacks the Run-up section"
grep -q 'AF = Nc/(N2-N1)' "$WORK/r.html" || fail "report lacks the critical-speed table"

case_begin "help"
run runup --help
expect_status 0
expect_stdout_has '--rpm-profile'

# bad input: each exits 2 with a message naming what is wrong
awk 'BEGIN { print "time_s,x,tacho"; for (i = 0; i < 2000; i++) printf "%.4f,%.6f,%d\n", i / 1000, sin(i / 10), (i >= 500 && i < 520) ? 5 : 0 }' >"$WORK/onepulse.csv"
awk 'BEGIN { print "time_s,rpm"; print "0,1000"; print "1,1100"; print "0.5,1200"; print "2,1300" }' >"$WORK/back.csv"
while IFS='|' read -r name args want; do
  case_begin "bad input: $name"
  # shellcheck disable=SC2086
  eval run runup $args
  expect_status 2
  expect_stderr_has "$want"
  expect_stdout_empty
done <<EOF2
tacho with fewer than two pulses|"$WORK/onepulse.csv" --channel x --tacho tacho|fewer than two tacho pulses
time column stepping backwards|"$CD" --channel vel_mm_s --rpm-profile "$WORK/back.csv"|line 4: time_s 0.5 does not increase
order above the angle-domain limit|"$CD" --tacho tacho --orders 1,17|order 17 is above the limit 16
tacho channel that does not exist|"$CD" --tacho nosuch|--tacho: .*nosuch
no speed source|"$CD"|exactly one of --tacho
order not a multiple of 1/R|"$CD" --tacho tacho --orders 1.3|not a positive multiple
EOF2
