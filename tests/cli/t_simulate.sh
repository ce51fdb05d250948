# vibra simulate: closed forms through the CLI, formats, and bad input.
last_x() { grep -v '^#' "$WORK/stdout" | tail -1 | cut -d, -f2; }
expect_last_x() { # expect_last_x WANT ATOL
  got=$(last_x)
  awk -v g="$got" -v w="$1" -v a="$2" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(g != "" && d <= a) }' \
    || fail "x(T) = '$got', want $2 (atol $3)"
}
write_file free.yaml <<'EOF2'
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
initial:
  - {dof: x, v: 0.02}
EOF2
write_file crit.yaml <<'EOF2'
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 10.0}
dampers:
  - {between: [ground, x], c: 14.142135623730951}
initial:
  - {dof: x, x: 2.0}
EOF2

for m in analytic exact rk45; do
  case_begin "simulate $m: x(1) = 0.01 sin 2"
  run simulate "$WORK/free.yaml" --duration 1 --dt 0.01 --method $m
  expect_status 0
  expect_stdout_has '^t_s,x_disp_m,x_vel_m_s,x_acc_m_s2'
  expect_last_x 0.0090929742682568 1e-10
done

case_begin "simulate: critically damped x(3) = 2 e^{-3 sqrt 2}(1 + 3 sqrt 2)"
run simulate "$WORK/crit.yaml" --duration 3 --dt 0.01 --method exact
expect_status 0
expect_last_x 0.15066925824242 1e-12

case_begin "simulate: json, reaction and spring forces on the example"
run simulate "$SRC/examples/three-storey-loads.yaml" --duration 0.2 --dt 0.01 --format json \
  --reaction --spring-forces
expect_status 0
expect_stdout_has '"samples"'
expect_stdout_has '"ground_reaction"'
if [ -x /usr/bin/python3 ]; then # JSON validity (python3 may be absent)
  /usr/bin/python3 -c 'import json, sys; d = json.load(sys.stdin); assert len(d["samples"]) == 21' \
    <"$WORK/stdout" || fail "invalid JSON or wrong sample count"
fi

case_begin "simulate: ground acceleration example runs"
run simulate "$SRC/examples/sdof-ground.yaml" --duration 1 --dt 0.005 --reaction
expect_status 0
expect_stdout_has 'relative to the ground'

case_begin "simulate: unknown DOF in a load exits 2 naming the line"
write_file bad-dof.yaml <<'EOF2'
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
loads:
  - {dof: y, step: {amplitude: 1}}
EOF2
run simulate "$WORK/bad-dof.yaml" --duration 1
expect_status 2
expect_stdout_empty
expect_stderr_has "line 6"
expect_stderr_has "unknown DOF 'y'"
expect_stderr_one_line

case_begin "simulate: negative duration and zero step exit 2"
run simulate "$WORK/free.yaml" --duration -1
expect_status 2
expect_stdout_empty
run simulate "$WORK/free.yaml" --duration 1 --dt 0
expect_status 2
expect_stdout_empty

write_file table.yaml <<'EOF2'
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
loads:
  - {dof: x, table: {file: force.csv}}
EOF2
case_begin "simulate: table with non-increasing time exits 2 naming its line"
printf 't_s,force_N\n0,0\n0.5,1\n0.5,2\n' >"$WORK/force.csv"
run simulate "$WORK/table.yaml" --duration 1
expect_status 2
expect_stdout_empty
expect_stderr_has "force.csv' line 4"

case_begin "simulate: table with a non-number cell exits 2 naming its line"
printf 't_s,force_N\n0,0\n0.5,abc\n' >"$WORK/force.csv"
run simulate "$WORK/table.yaml" --duration 1
expect_status 2
expect_stderr_has "force.csv' line 3"

case_begin "simulate: a step too large for the requested accuracy exits 2"
run simulate "$WORK/free.yaml" --duration 10 --dt 0.5 --method newmark
expect_status 2
expect_stdout_empty
expect_stderr_has "step too large"

case_begin "simulate: analytic needs one DOF"
run simulate "$SRC/examples/three-storey-loads.yaml" --duration 1 --method analytic
expect_status 2
expect_stdout_empty

case_begin "simulate: --plot draws the time histories"
run simulate "$SRC/examples/sdof-forced.yaml" --duration 10 --dt 0.01 --plot "$WORK/h.svg"
if grep -q "PLplot" "$WORK/stderr"; then
  expect_status 2
else
  expect_status 0
  grep -q '<svg' "$WORK/h.svg" || fail "no SVG written"
fi

case_begin "simulate: a diverging response stops with exit 1 and prints no NaN"
write_file unstable.yaml <<'EOF2'
masses:
  - {dof: x, m: 1.0}
springs:
  - {between: [ground, x], k: -400.0}
initial:
  - {dof: x, x: 1}
EOF2
run simulate "$WORK/unstable.yaml" --duration 100 --dt 0.01
expect_status 1
expect_stderr_has "not finite"
if grep -qi 'nan\|inf' "$WORK/stdout"; then fail "NaN or Inf printed"; fi

# Issue 9: a step at t0 = 0.0105 s and a rectangular pulse between the 0.01 s samples:
# exact must equal the closed form (analytic) to round-off (it was 3.3 % of the peak off)
write_file corners.yaml <<'EOF2'
masses:
  - {dof: x, m: 1.0}
springs:
  - {between: [ground, x], k: 394.784176}
loads:
  - {dof: x, step: {amplitude: 1.0, t0: 0.0105}}
  - {dof: x, pulse: {shape: rectangular, amplitude: 0.7, t0: 0.3333, duration: 0.1234}}
EOF2
for t in 0.19 0.59 0.99; do
  case_begin "simulate issue 9: exact = closed form at t = $t with corners between samples"
  run simulate "$WORK/corners.yaml" --duration 1 --dt 0.01 --method analytic
  want=$(grep -v '^#' "$WORK/stdout" | awk -F, -v t=$t '$1 + 0 > t - 1e-9 && $1 + 0 < t + 1e-9 { print $2 }')
  run simulate "$WORK/corners.yaml" --duration 1 --dt 0.01 --method exact
  expect_status 0
  got=$(grep -v '^#' "$WORK/stdout" | awk -F, -v t=$t '$1 + 0 > t - 1e-9 && $1 + 0 < t + 1e-9 { print $2 }')
  awk -v g="$got" -v w="$want" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(g != "" && w != "" && d <= 1e-14) }' \
    || fail "x($t) = '$got', closed form '$want' (atol 1e-14, peak 5e-3)"
done
