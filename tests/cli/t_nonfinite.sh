# Results that overflow (issue 9): never printed as numbers (CSV 0 or inf, JSON
# null), but refused with exit 2 and one message naming what overflowed;
# nothing written to -o files. Also the damped and undamped modal edge cases
# where the eigenproblem leaves the double range.

# expect_overflow WHAT: exit 2, one error line containing WHAT, nothing on stdout.
expect_overflow() {
  expect_status 2
  expect_stderr_one_line
  expect_stderr_has "$1"
  expect_stdout_empty
}
# sine_csv NAME AMPLITUDE: 1024 samples at 1 kHz of a 50 Hz sine.
sine_csv() {
  awk -v a="$2" 'BEGIN { print "time_s,acc"; for (i = 0; i < 1024; i++)
    printf "%.6f,%.9g\n", i / 1000, a * sin(2 * 3.14159265358979 * 50 * i / 1000) }' >"$WORK/$1"
}
sine_csv big.csv 1e160
sine_csv huge.csv 1e300
E="$SRC/examples"

case_begin "spectrum of samples near 1e160 overflows: exit 2 in every format and scaling"
for args in "" "--format json" "--scaling psd" "--scaling psd --format json" "--spectrogram"; do
  # shellcheck disable=SC2086
  run spectrum "$WORK/big.csv" --nfft 256 $args
  expect_overflow 'spectrum overflows'
done

case_begin "spectrum overflow leaves no --output file"
mkdir "$WORK/out"
run spectrum "$WORK/big.csv" --nfft 256 --output "$WORK/out/s.csv"
expect_overflow 'spectrum overflows'
[ -z "$(ls -A "$WORK/out")" ] || fail "left: $(ls -A "$WORK/out")"

case_begin "levels of samples near 1e160: exit 2"
run levels "$WORK/big.csv" --nfft 256
expect_status 2
expect_stderr_has 'overflow'

case_begin "gm of a 1e300 m/s2 record: Arias intensity overflows, exit 2"
run gm "$WORK/huge.csv" --units m/s2
expect_overflow 'Arias intensity is not finite'
run gm "$WORK/huge.csv" --units m/s2 --format json
expect_overflow 'Arias intensity is not finite'

case_begin "rsa with PSA = 1e308: displacements overflow, exit 2"
write_file psa.csv <<'EOF2'
period_s,psa_m_s2
0,1e308
10,1e308
EOF2
run rsa "$E/three-storey.yaml" --spectrum "$WORK/psa.csv"
expect_overflow 'not finite'
run rsa "$E/three-storey.yaml" --spectrum "$WORK/psa.csv" --format json
expect_overflow 'not finite'

case_begin "modes: a 1e-306 kg mass beside 1e5 N/m overflows the scaled problem, exit 2"
write_file tiny.yaml <<'EOF2'
masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: 1e-306}
springs:
  - {between: [ground, a], k: 1e5}
  - {between: [a, b], k: 1e5}
EOF2
run modes "$WORK/tiny.yaml"
expect_overflow 'mass-scaled stiffness overflows at DOF 2'
if grep -q rigid "$WORK/stdout"; then fail "overflow shown as rigid modes"; fi

case_begin "modes: omega^2 beyond the double range (k = 8e307 N/m on 1 kg), exit 2"
write_file kbig.yaml <<'EOF2'
masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: 1.0}
springs:
  - {between: [ground, a], k: 8e307}
  - {between: [a, b], k: 8e307}
EOF2
run modes "$WORK/kbig.yaml" --format json
expect_overflow 'eigenvalue 2 overflows'

# damper C on DOF a of a 1 kg / 2 kg chain on 1e5 N/m springs
damper_model() {
  cat >"$WORK/c$1.yaml" <<EOF2
masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: 2.0}
springs:
  - {between: [ground, a], k: 1e5}
  - {between: [a, b], k: 1e5}
dampers:
  - {between: [ground, a], c: $1}
EOF2
}

case_begin "modes: a huge damper (1e20 and 1e160 N s/m) is refused, not shown as zeta = 0"
for c in 1e20 1e160; do
  damper_model "$c"
  run modes "$WORK/c$c.yaml" --format csv
  expect_overflow 'not resolved in double precision'
done

case_begin "modes: a stiff damper (1e6 N s/m) locks DOF a: b oscillates at sqrt(k/m_b)"
# Reference: a held by the damper, b on its 1e5 N/m spring: omega = sqrt(1e5/2) =
# 223.607 rad/s = 35.588 Hz, lightly damped; the other mode is overdamped.
damper_model 1e6
run modes "$WORK/c1e6.yaml" --format json
expect_status 0
expect_number damped_freq_hz 35.5881 1e-4
expect_stdout_has '"damped_kind": "underdamped"'
expect_stdout_has '"damped_kind": "overdamped"'

case_begin "modes: a state matrix at the double range makes dgeev fail: VB_ELAPACK, exit 1"
write_file lapack.yaml <<'EOF2'
masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: 1.0}
springs:
  - {between: [ground, a], k: 1e308}
  - {between: [ground, b], k: 1e308}
dampers:
  - {between: [a, b], c: 1e308}
EOF2
run modes "$WORK/lapack.yaml"
expect_status 1
expect_stderr_one_line
expect_stderr_has 'dgeev returned a non-finite root'
expect_stdout_empty
