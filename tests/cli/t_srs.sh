# vibra srs: half-sine closed forms on a synthetic pulse; option errors.
# Half sine of 1 m/s2 and 11 ms at 100 kHz, one column.
awk 'BEGIN { pi = 3.14159265358979; print "# half sine, acceleration in m/s^2";
  for (i = 0; i <= 1100; i++) printf "%.12g\n", sin(pi * i / 1100) }' >"$WORK/hs.txt"

case_begin "srs: undamped half sine, pi/2 at fn tau = 0.5 and sqrt(3) at fn tau = 1"
run srs "$WORK/hs.txt" --fs 100000 --damping 0 --freqs 45.454545454545:90.909090909091 --per-octave 1
expect_status 0
expect_stdout_has '^freq_hz,maximax_abs_accel_m_s2'
expect_near "$(csv_field 1 2)" 1.5707963 1e-4 "maximax(0.5)"
expect_near "$(csv_field 2 2)" 1.7320508 1e-4 "maximax(1.0)"

case_begin "srs: residual and primary, json"
run srs "$WORK/hs.txt" --fs 100000 --damping 0 --freqs 90.909090909091:90.909090909091 --peak primary --format json
expect_status 0
expect_stdout_has '"peak": "primary"'
expect_stdout_has '"quantity": "absolute-acceleration"'

case_begin "srs: Q default and pseudo-velocity"
run srs "$WORK/hs.txt" --fs 100000 --freqs 10:1000 --quantity pseudo-velocity
expect_status 0
expect_stdout_has '^freq_hz,maximax_pseudo_vel_m_s'

case_begin "srs: a one-column file needs --fs; frequency above fs/2 is rejected"
run srs "$WORK/hs.txt"
expect_status 2
expect_stderr_has "dt"
run srs "$WORK/hs.txt" --fs 1000 --freqs 10:900
expect_status 2
expect_stdout_empty
run srs "$WORK/hs.txt" --fs 100000 --peak biggest
expect_status 2

case_begin "srs: --plot writes the pseudo-velocity SRS on tripartite paper"
run srs "$WORK/hs.txt" --fs 100000 --freqs 10:5000 --plot "$WORK/srs.svg"
if ! grep -q 'built without PLplot' "$WORK/stderr"; then
  expect_status 0
  grep -q '<svg' "$WORK/srs.svg" || fail "no srs.svg"
fi
