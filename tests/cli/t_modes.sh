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
