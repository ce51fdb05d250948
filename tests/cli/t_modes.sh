# vibra modes: examples, formats, help.
case_begin "sdof example: omega_n = sqrt(k/m) = 2 rad/s"
run modes "$SRC/examples/sdof.yaml" --format json
expect_status 0
expect_number omega_rad_s 2 1e-14
expect_number total_mass_kg 5 1e-15

case_begin "csv has a header row with units"
run modes "$SRC/examples/two-dof.yaml" --format csv
expect_status 0
expect_stdout_has '^mode,kind,omega_rad_s,freq_hz,period_s'

case_begin "table by default"
run modes "$SRC/examples/three-storey.yaml"
expect_status 0
expect_stdout_has 'freq_hz'

case_begin "help forms"
run --help; expect_status 0; expect_stdout_has 'modes'
run help modes; expect_status 0; expect_stdout_has '--format'
run modes --help; expect_status 0; expect_stdout_has '--damped'
run --version; expect_status 0; expect_stdout_has '^vibra [0-9]'

case_begin "unknown option exits 2"
run modes "$SRC/examples/sdof.yaml" --frobnicate
expect_status 2
expect_stdout_empty

case_begin "bad format choice exits 2"
run modes "$SRC/examples/sdof.yaml" --format xml
expect_status 2

case_begin "negative stiffness makes a mode unstable, reported as such, never NaN"
write_file neg.yaml <<'EOF2'
name: inverted pendulum-like SDOF
masses:
  - {dof: x, m: 2.0}
springs:
  - {between: [ground, x], k: 5.0}
  - {between: [ground, x], k: -13.0}   # net -8 N/m: growth rate sqrt(8/2) = 2 1/s
EOF2
run modes "$WORK/neg.yaml" --format json
expect_status 0
expect_stdout_has '"kind": "unstable"'
expect_number omega_rad_s 2 1e-14
if grep -qi nan "$WORK/stdout"; then fail "NaN in output"; fi
# issue 9: an unstable mode has no frequency (it was "freq_hz": 0)
expect_stdout_has '"freq_hz": null'
if grep -q '"freq_hz": 0' "$WORK/stdout"; then fail "unstable mode printed with freq_hz 0"; fi
run modes "$WORK/neg.yaml" --format csv
expect_stdout_has '^1,unstable,[0-9.]*,,,'

case_begin "rigid-body mode of the free-free rotor: period null, frequency 0"
run modes "$SRC/examples/torsional-three-rotor.yaml" --format json
expect_status 0
expect_stdout_has '"kind": "rigid"'
expect_stdout_has '"period_s": null'

case_begin "damped modes: zeta and damped_freq_hz present when the model has damping"
run modes "$SRC/examples/three-storey.yaml" --format json
expect_status 0
expect_stdout_has '"zeta"'
expect_stdout_has '"damped_freq_hz"'

case_begin "no zeta for an undamped model"
run modes "$SRC/examples/two-dof.yaml" --format json
expect_status 0
if grep -q '"zeta"' "$WORK/stdout"; then fail "zeta present without damping"; fi
