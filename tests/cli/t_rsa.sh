# vibra rsa: three-storey example with a flat spectrum; warnings and errors.
# Flat PSA = 2.385 m/s2 from 0.01 to 10 s: with one mode, base shear = m_eff,1 * PSA.
printf 'period_s,psa_m_s2\n0.01,2.385\n10,2.385\n' >"$WORK/flat.csv"

case_begin "rsa: one mode, base shear = effective mass * PSA, mass warning"
run modes "$SRC/examples/three-storey.yaml" --format json
meff=$(grep -o '"effective_mass_kg": [-+0-9.eE]*' "$WORK/stdout" | head -1 | sed 's/.*: //')
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/flat.csv" --modes 1 --format json
expect_status 0
expect_number base_shear_n "$(awk -v m="$meff" 'BEGIN { printf "%.17g", m * 2.385 }')" 1e-12
expect_stdout_has '"mass_warning": true'
expect_stderr_has 'warning: rsa: the 1 modes included carry'

case_begin "rsa: all modes, table, no warning"
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/flat.csv" --combine srss
expect_status 0
expect_stdout_has 'base shear'
[ ! -s "$WORK/stderr" ] || fail "unexpected stderr: $(cat "$WORK/stderr")"

case_begin "rsa: rspec output works as the spectrum (damping column picked)"
awk 'BEGIN { print "time,acc (g)"; for (i = 0; i < 2000; i++) printf "%g,%g\n", i * 0.01, 0.3 * sin(6.283 * 2.2 * i * 0.01) * exp(-0.2 * i * 0.01) }' >"$WORK/rec.csv"
run rspec "$WORK/rec.csv" --damping 0.02,0.05 --periods 0.05:5:100
cp "$WORK/stdout" "$WORK/rs.csv"
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/rs.csv" --damping 0.05 --format json
expect_status 0
expect_stdout_has '"floor_displacement_m"'
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/rs.csv" --damping 0.03
expect_status 2
expect_stderr_has 'damping 0.03'

case_begin "rsa: period outside the spectrum, missing --spectrum"
printf 'period_s,psa_m_s2\n1,2\n2,2\n' >"$WORK/short.csv"
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/short.csv"
expect_status 2
expect_stdout_empty
expect_stderr_has 'mode 1'
run rsa "$SRC/examples/three-storey.yaml"
expect_status 2
printf 'period,psa\n1,2\n' >"$WORK/bad.csv"
run rsa "$SRC/examples/three-storey.yaml" --spectrum "$WORK/bad.csv"
expect_status 2
expect_stderr_has "bad.csv' line 1"

case_begin "rsa: parallel springs get distinct names; forces share the base shear"
cat >"$WORK/par.yaml" <<'YAML'
name: parallel
masses:
  - {dof: a, m: 1000}
springs:
  - {between: [ground, a], k: 1.0e6}
  - {between: [ground, a], k: 2.0e6}
YAML
run rsa "$WORK/par.yaml" --spectrum "$WORK/flat.csv" --format json
expect_status 0
expect_stdout_has '"ground-a#2": '
expect_number base_shear_n 2385 1e-12
expect_number ground-a 795 1e-12 2
