# vibra frf --sparse: equal to the dense path (--no-refine, same grid) to 1e-9
# of each column's largest value, with the same columns; massless nodes; a
# free-free model's 0 Hz left out; bad input.
# sparse_vs_dense MODEL ARGS...: run both and compare.
sparse_vs_dense() {
  m=$1; shift
  run frf "$m" "$@" --sparse; expect_status 0; cp "$WORK/stdout" "$WORK/sparse.out"
  run frf "$m" "$@" --dense --no-refine; expect_status 0; cp "$WORK/stdout" "$WORK/dense.out"
  same_csv "$WORK/sparse.out" "$WORK/dense.out" 1e-9
}

case_begin "frf --sparse: receptance, mobility, accelerance equal the dense path"
for q in receptance mobility accelerance; do
  sparse_vs_dense "$SRC/examples/absorber-floor.yaml" --input slab_mid --output column \
    --quantity $q --to-hz 40 --points 301
done

case_begin "frf --sparse: base and force transmissibility equal the dense path"
sparse_vs_dense "$SRC/examples/sdof-ground.yaml" --output x --quantity transmissibility \
  --to-hz 5 --points 101
sparse_vs_dense "$SRC/examples/absorber-floor.yaml" --output beam \
  --quantity relative-transmissibility --to-hz 40 --points 101
sparse_vs_dense "$SRC/examples/absorber-floor.yaml" --input beam \
  --quantity force-transmissibility --from-hz 1 --to-hz 40 --points 50 --log

case_begin "frf --sparse: a massless spring node kept (sparse) or condensed (dense) gives one FRF"
write_file node.yaml <<'YAML'
masses:
  - {dof: a, m: 2.3}
  - {dof: b, m: 1.7}
springs:
  - {between: [ground, a], k: 5100}
  - {between: [a, p], k: 3300}
  - {between: [p, b], k: 2900}
  - {between: [p, ground], k: 700}
dampers:
  - {between: [ground, a], c: 3.1}
  - {between: [a, b], c: 1.3}
YAML
sparse_vs_dense "$WORK/node.yaml" --input b --output a --to-hz 15 --points 200
sparse_vs_dense "$WORK/node.yaml" --input a --output b --from-hz 0.1 --to-hz 15 --points 200
# the massless node itself: exact on both paths for a force on a mass
sparse_vs_dense "$WORK/node.yaml" --input a --output p --to-hz 15 --points 200

case_begin "frf --sparse: json has the dense path's keys"
run frf "$SRC/examples/absorber-floor.yaml" --input slab_mid --output column --to-hz 40 \
  --points 11 --sparse --format json
expect_status 0
for k in quantity input output unit method freq_hz re im abs phase_deg; do
  expect_stdout_has "\"$k\""
done
expect_stdout_has '"method": "sparse-direct"'

case_begin "frf --sparse: a free-free model leaves 0 Hz out, as the dense path"
run frf "$SRC/examples/torsional-three-rotor.yaml" --input engine --output generator \
  --to-hz 300 --points 4 --sparse
expect_status 0
[ "$(csv_field 1 1)" = 100 ] || fail "first frequency $(csv_field 1 1), want 100"
expect_stdout_has '# abs in rad/(N\*m)'

case_begin "frf --sparse: progress goes to stderr only"
run frf "$SRC/examples/absorber-floor.yaml" --input slab_mid --output column --to-hz 40 \
  --points 11 --sparse --progress
expect_status 0
grep -q 'frequencies\|frf:' "$WORK/stdout" && fail "progress on stdout"
expect_stderr_has 'frequencies'
[ "$(grep -vc '^#' "$WORK/stdout")" -eq 12 ] || fail "not 11 rows and a header"

case_begin "frf --sparse --method modal: modes below 2 f_top plus residual flexibility"
# A 400-mass chain with Rayleigh (classical) damping: the modal sum over the
# modes below 10 Hz with the residual flexibility of the rest agrees with the
# direct solves to 2e-3 of max |H| over 0-5 Hz, and exactly (1e-10) at 0 Hz,
# where the residual makes the static part exact; without the truncated modes'
# residual it would not (tests/response/test_frf_sparse.c measures that).
awk 'BEGIN { n = 400; print "masses:"; for (i = 1; i <= n; i++) printf "  - {dof: x%d, m: 1.5}\n", i;
  print "springs:"; print "  - {between: [ground, x1], k: 2.0e4}"
  for (i = 2; i <= n; i++) printf "  - {between: [x%d, x%d], k: 2.0e4}\n", i - 1, i
  print "damping: {rayleigh: {alpha: 0.05, beta: 1.0e-5}}" }' >"$WORK/chain400.yaml"
run frf "$WORK/chain400.yaml" --input x1 --output x300 --sparse --to-hz 5 --points 41
expect_status 0; cp "$WORK/stdout" "$WORK/direct.out"
run frf "$WORK/chain400.yaml" --input x1 --output x300 --sparse --method modal --to-hz 5 --points 41
expect_status 0; cp "$WORK/stdout" "$WORK/modal.out"
expect_stdout_has "method sparse-modal"
same_csv "$WORK/modal.out" "$WORK/direct.out" 2e-3
d0=$(grep -v '^#' "$WORK/direct.out" | awk -F, 'NR == 2 { print $4 }')
m0=$(grep -v '^#' "$WORK/modal.out" | awk -F, 'NR == 2 { print $4 }')
expect_near "$m0" "$d0" 1e-10

case_begin "frf --sparse: bad input"
while IFS='|' read -r want msg args; do
  # shellcheck disable=SC2086
  run frf $args
  expect_status "$want"
  expect_stderr_has "$msg"
done <<EOT
2|needs --to-hz|$SRC/examples/absorber-floor.yaml --input beam --output beam --sparse
2|not both|$SRC/examples/absorber-floor.yaml --input beam --output beam --to-hz 9 --sparse --dense
2|dense path's resonance|$SRC/examples/absorber-floor.yaml --input beam --output beam --to-hz 9 --sparse --peaks
2|--modal-cutoff must be > 1|$SRC/examples/absorber-floor.yaml --input beam --output beam --to-hz 9 --sparse --method modal --modal-cutoff 1
2|--method must be one of|$SRC/examples/absorber-floor.yaml --input beam --output beam --to-hz 9 --sparse --method exact
2|unknown DOF|$SRC/examples/absorber-floor.yaml --input bean --output beam --to-hz 9 --sparse
2|modal damping ratios|$SRC/examples/three-storey.yaml --input floor1 --output floor3 --to-hz 9 --sparse
2|give --input|$SRC/examples/absorber-floor.yaml --output beam --to-hz 9 --sparse
EOT
