# vibra simulate --sparse: newmark and hht on sparse matrices equal the dense
# path to 1e-9 of each column's largest value, with the same columns (spring
# forces and the ground reaction too); a massless spring node; bad input.
# sparse_vs_dense MODEL ARGS...: run both and compare.
sparse_vs_dense() {
  m=$1; shift
  run simulate "$m" "$@" --sparse; expect_status 0; cp "$WORK/stdout" "$WORK/sparse.out"
  run simulate "$m" "$@" --dense; expect_status 0; cp "$WORK/stdout" "$WORK/dense.out"
  same_csv "$WORK/sparse.out" "$WORK/dense.out" 1e-9
}

case_begin "simulate --sparse: newmark and hht equal the dense path (sdof, harmonic load, initial velocity)"
for m in newmark hht; do
  sparse_vs_dense "$SRC/examples/sdof-forced.yaml" --duration 20 --dt 0.01 --method $m --reaction
done

case_begin "simulate --sparse: every load kind, a massless node, spring forces and reaction"
write_file loads.yaml <<'YAML'
masses:
  - {dof: m1, m: 2.3}
  - {dof: m2, m: 1.7}
  - {dof: m3, m: 0.9}
springs:
  - {between: [ground, m1], k: 5100, name: s1}
  - {between: [m1, m2], k: 3300}
  - {between: [m2, p], k: 2900}
  - {between: [p, m3], k: 4100}
dampers:
  - {between: [ground, m1], c: 3.1}
  - {between: [m2, m3], c: 1.3}
damping:
  rayleigh: {alpha: 0.21, beta: 1.3e-4}
loads:
  - {dof: m1, harmonic: {amplitude: 13.0, freq_hz: 2.7, phase_deg: 30}}
  - {dof: m2, step: {amplitude: 7.0, t0: 0.1234}}
  - {dof: m3, ramp: {rate: 40.0, t0: 0.2071, t1: 0.5113}}
  - {dof: m2, impulse: {magnitude: 0.37, t0: 0.3319}}
  - {dof: m1, pulse: {shape: triangular, amplitude: 9.0, duration: 0.0917, t0: 0.6}}
initial:
  - {dof: m1, x: 0.002, v: -0.03}
YAML
for m in newmark hht; do
  sparse_vs_dense "$WORK/loads.yaml" --duration 1.5 --dt 0.004 --method $m --spring-forces \
    --reaction --steps-per-period 0
done

case_begin "simulate --sparse: ground acceleration, json equals the dense json"
printf 't_s,acc_g\n0,0\n0.0513,0.25\n0.1177,-0.17\n0.2,0.09\n0.31,0\n' >"$WORK/rec.csv"
write_file ground.yaml <<YAML
masses:
  - {dof: a, m: 1200}
  - {dof: b, m: 800}
springs:
  - {between: [ground, a], k: 2.1e6}
  - {between: [a, b], k: 9.7e5}
dampers:
  - {between: [ground, a], c: 3300}
loads:
  - {ground_acceleration: {file: rec.csv, scale: 9.81}}
YAML
sparse_vs_dense "$WORK/ground.yaml" --duration 1 --dt 0.002 --method newmark
run simulate "$WORK/ground.yaml" --duration 0.1 --dt 0.01 --method hht --sparse --format json
expect_status 0
cp "$WORK/stdout" "$WORK/s.json"
run simulate "$WORK/ground.yaml" --duration 0.1 --dt 0.01 --method hht --dense --format json
expect_status 0
if [ -x /usr/bin/python3 ]; then
  /usr/bin/python3 - "$WORK/s.json" "$WORK/stdout" <<'PY' || fail "json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a.keys() == b.keys() and a["dofs"] == b["dofs"] and a["relative_to_ground"]
for sa, sb in zip(a["samples"], b["samples"], strict=True):
    for k in "xva":
        for u, v in zip(sa[k], sb[k], strict=True):
            assert abs(u - v) <= 1e-9 * (1 + abs(v)) * max(1e-30, max(abs(w) for w in sb[k]) or 1), (k, u, v)
PY
fi

case_begin "simulate --sparse: default method newmark, progress on stderr only"
run simulate "$SRC/examples/sdof-forced.yaml" --duration 2 --sparse --progress
expect_status 0
expect_stdout_has '# simulate, method newmark'
grep -q 'steps' "$WORK/stdout" && fail "progress on stdout"
expect_stderr_has 'steps'

case_begin "simulate --sparse: bad input"
write_file initial.yaml <<'YAML'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, p], k: 10}
  - {between: [p, a], k: 10}
initial:
  - {dof: p, x: 0.1}
YAML
while IFS='|' read -r want msg args; do
  # shellcheck disable=SC2086
  run simulate $args
  expect_status "$want"
  expect_stderr_has "$msg"
done <<EOT
2|newmark or hht|$SRC/examples/sdof-forced.yaml --duration 1 --sparse --method exact
2|not both|$SRC/examples/sdof-forced.yaml --duration 1 --sparse --dense
2|modal damping ratios|$SRC/examples/three-storey-loads.yaml --duration 1 --sparse
2|conditionally stable|$SRC/examples/sdof-forced.yaml --duration 1 --sparse --beta 0.1
2|give --duration|$SRC/examples/sdof-forced.yaml --sparse
2|line 7|$WORK/initial.yaml --duration 1 --sparse
2|step too large|$SRC/examples/sdof-forced.yaml --duration 10 --dt 1 --sparse
EOT
