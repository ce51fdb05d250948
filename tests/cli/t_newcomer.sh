# Issue 9, item 6: newcomer friction. Unknown keys suggest the nearest known
# one, columns in vibra's style state units, an empty peak table says why,
# levels on short records, natural frequencies in rpm.
suggest_case() { # suggest_case NAME COMMAND STDERR-PATTERN  (model text on stdin)
  case_begin "$1"
  write_file model.yaml
  if [ "$2" = simulate ]; then run simulate "$WORK/model.yaml" --duration 1; else run "$2" "$WORK/model.yaml"; fi
  expect_status 2
  expect_stdout_empty
  expect_stderr_one_line
  expect_stderr_has "$3"
}

suggest_case "top-level 'mass' suggests 'masses'" modes "line 1: mass: unknown key 'mass' (did you mean 'masses'?)" <<'EOF2'
mass:
  - {dof: a, m: 1.0}
EOF2

suggest_case "'mass' in a mass suggests 'm'" modes "masses\[1\].mass: unknown key 'mass' (did you mean 'm'?)" <<'EOF2'
masses:
  - {dof: a, mass: 1.0}
EOF2

suggest_case "a typo within two edits: 'sprngs' -> 'springs'" modes "did you mean 'springs'" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
sprngs:
  - {between: [ground, a], k: 1}
EOF2

suggest_case "'zeta' under damping suggests 'modal' (synonym)" modes "damping.zeta: unknown key 'zeta' (did you mean 'modal'?)" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, a], k: 1}
damping: {zeta: 0.05}
EOF2

suggest_case "'x0' in initial suggests 'x'" simulate "initial\[1\].x0: unknown key 'x0' (did you mean 'x'?)" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, a], k: 1}
initial:
  - {dof: a, x0: 0.1}
EOF2

suggest_case "no suggestion for a key far from every known one" modes "unknown key 'colour'$" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
colour: red
EOF2

case_begin "unit from the column name: acc_g read as g by rspec (no --units) and spectrum"
awk 'BEGIN { print "t_s,acc_g"; for (i = 0; i < 2000; i++) printf "%.4f,%.17g\n", i / 200, 0.1 * sin(2 * 3.14159265358979 * 5 * i / 200) }' >"$WORK/g.csv"
run rspec "$WORK/g.csv" --periods 0.01:0.02:2
expect_status 0
expect_stdout_has 'units in file g'
run spectrum "$WORK/g.csv" --nfft 400 --window rect
expect_status 0
expect_stdout_has '^freq_hz,amplitude_peak_g$'
expect_near "$(csv_field 11 2)" 0.1 1e-6 "5 Hz amplitude in g"
run levels "$WORK/g.csv" --format json --band 1-99
expect_status 0
expect_stdout_has '"unit": "g"'
# velocity of a 0.1 g sine at 5 Hz: 0.1 g0 / (2 pi 5) / sqrt 2, mm/s
expect_number velocity_rms_mm_s "$(awk 'BEGIN { printf "%.17g", 0.980665 / (10 * 3.14159265358979) / sqrt(2) * 1000 }')" 0.01

case_begin "unit from the column name: acc_gal and acc_cm_s2 are cm/s^2"
sed 's/acc_g/acc_gal/' "$WORK/g.csv" >"$WORK/gal.csv"
run rspec "$WORK/gal.csv" --periods 0.01:0.02:2
expect_status 0
expect_stdout_has 'units in file gal'
sed 's/acc_g/acc_cm_s2/' "$WORK/g.csv" >"$WORK/cm.csv"
run levels "$WORK/cm.csv" --format json --band 1-99
expect_status 0
expect_stdout_has '"unit": "cm/s^2"'
expect_number velocity_rms_mm_s "$(awk 'BEGIN { printf "%.17g", 0.001 / (10 * 3.14159265358979) / sqrt(2) * 1000 }')" 0.01

case_begin "--unit and --units still override the column name"
run spectrum "$WORK/g.csv" --nfft 400 --unit m/s^2
expect_status 0
expect_stdout_has '^freq_hz,amplitude_peak_m_s2$'
run rspec "$WORK/g.csv" --units m/s2 --periods 0.01:0.02:2
expect_status 0
expect_stdout_has 'units in file m/s2'

case_begin "frf --peaks on an undamped model says why the table is empty"
run frf "$SRC/examples/two-dof.yaml" --input x1 --output x1 --peaks
expect_status 0
expect_stderr_has "no peaks: the model is undamped"
expect_stdout_has '^# no peaks: the model is undamped'
run frf "$SRC/examples/two-dof.yaml" --input x1 --output x1 --format json
expect_status 0
expect_stdout_has '"peaks_note": "the model is undamped'
run frf "$SRC/examples/sdof-forced.yaml" --input x --output x --format json
expect_status 0
if grep -q peaks_note "$WORK/stdout"; then fail "a note although there are peaks"; fi

case_begin "levels on a record shorter than the default segment (8192)"
awk 'BEGIN { print "t_s,acc_m_s2"; for (i = 0; i < 3000; i++) printf "%.17g,%.17g\n", i / 2000, sin(2 * 3.14159265358979 * 80 * i / 2000) }' >"$WORK/short.csv"
run levels "$WORK/short.csv" --format json
expect_status 0
expect_stderr_has "3000 samples, fewer than the default segment 8192: nfft 2048"
expect_number rms 0.70710678 1e-3
# 1 m/s^2 sine at 80 Hz: velocity 1 / (2 pi 80) / sqrt 2 m/s
expect_number velocity_rms_mm_s "$(awk 'BEGIN { printf "%.17g", 1000 / (160 * 3.14159265358979) / sqrt(2) }')" 0.01
run levels "$WORK/short.csv" --format json --nfft 1024
expect_status 0
if grep -q "default segment" "$WORK/stderr"; then fail "note although --nfft was given"; fi
run levels "$WORK/short.csv" --nfft 4096
expect_status 2
expect_stderr_has "nfft 4096 is larger than the record"

case_begin "spectrum of a wide file: a long record is not taken for a short one"
# 300 channels: the reader hands over at most 2^20 values a call (3495 frames),
# fewer than the default segment; the record holds 4500 frames, so nfft stays 4096.
awk 'BEGIN { printf "t_s"; for (c = 1; c <= 300; c++) printf ",ch%d_m_s2", c; print ""; for (i = 0; i < 4500; i++) { printf "%g", i / 1000; for (c = 1; c <= 300; c++) printf ",%.2f", sin(0.3 * i + c); print "" } }' >"$WORK/wide.csv"
run spectrum "$WORK/wide.csv" --channel ch7_m_s2 --format json
expect_status 0
expect_number nfft 4096 0
if grep -q "default segment" "$WORK/stderr"; then fail "a 4500-sample record taken as short: $(cat "$WORK/stderr")"; fi
run spectrum "$WORK/wide.csv" --format json
expect_status 0
expect_number nfft 4096 0

case_begin "modes: natural frequencies also in rpm"
run modes "$SRC/examples/sdof.yaml" --format json
expect_status 0
expect_number freq_rpm "$(awk 'BEGIN { printf "%.17g", 60 / 3.14159265358979323846 }')" 1e-14
run modes "$SRC/examples/two-dof.yaml" --format csv
expect_status 0
expect_stdout_has '^mode,kind,omega_rad_s,freq_hz,period_s,.*,shape_x2,freq_rpm$'
expect_near "$(csv_field 1 11)" 95.492965855137 1e-12 "freq_rpm of mode 1 (60 x 10/(2 pi))"
run modes "$SRC/examples/two-dof.yaml"
expect_stdout_has 'freq_hz        rpm'

case_begin "spectrum columns square every factor of a product unit (t_n_m: N*m)"
awk 'BEGIN { print "t_s,t_n_m"; for (i = 0; i < 512; i++) printf "%g,%g\n", i / 100, sin(i) }' >"$WORK/torque.csv"
run spectrum "$WORK/torque.csv" --nfft 256 --scaling psd
expect_status 0
expect_stdout_has '^freq_hz,psd_N2_m2_per_hz$'
