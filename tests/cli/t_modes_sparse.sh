# vibra modes on the sparse path: --modes, --band, --sparse/--dense, bad input.
# The grid: a p x q lattice of masses m joined to their neighbours by springs
# k, the edges held to ground; omega^2 = (k/m)(4 sin^2(i pi/(2(p+1))) +
# 4 sin^2(j pi/(2(q+1)))) (closed form, tests/data/README.md "Sparse modes").

# grid P Q K M > FILE: the lattice as a lumped YAML model.
grid() {
  awk -v p="$1" -v q="$2" -v k="$3" -v m="$4" 'BEGIN {
    print "name: grid " p " x " q; print "masses:";
    for (i = 0; i < p; i++) for (j = 0; j < q; j++) printf "  - {dof: n%d_%d, m: %s}\n", i, j, m;
    print "springs:";
    for (i = 0; i < p; i++) for (j = 0; j < q; j++) {
      a = "n" i "_" j; r = (i + 1 < p) ? "n" (i + 1) "_" j : "ground"; u = (j + 1 < q) ? "n" i "_" (j + 1) : "ground";
      printf "  - {between: [%s, %s], k: %s}\n", a, r, k; printf "  - {between: [%s, %s], k: %s}\n", a, u, k;
      if (i == 0) printf "  - {between: [%s, ground], k: %s}\n", a, k;
      if (j == 0) printf "  - {between: [%s, ground], k: %s}\n", a, k } }'
}
# grid_freq P Q K M N: the N-th lowest closed-form natural frequency, Hz.
grid_freq() {
  awk -v p="$1" -v q="$2" -v k="$3" -v m="$4" -v n="$5" 'BEGIN { pi = atan2(0, -1);
    for (i = 1; i <= p; i++) for (j = 1; j <= q; j++) {
      a = sin(i * pi / (2 * (p + 1))); b = sin(j * pi / (2 * (q + 1)));
      printf "%.17g\n", sqrt(k / m * 4 * (a * a + b * b)) / (2 * pi) } }' | sort -g | sed -n "${5}p"
}

grid 53 41 2385 1.7 >"$WORK/grid.yaml"   # 2173 DOFs: above the 2000-DOF threshold

case_begin "large model takes the sparse path by itself: lowest 10 against the closed form"
run modes "$WORK/grid.yaml" --format json
expect_status 0
expect_stdout_has '"name": "shift-invert Lanczos'
n=$(grep -c '"mode": ' "$WORK/stdout"); [ "$n" -eq 10 ] || fail "$n modes, want 10"
for i in 1 2 5 10; do expect_number freq_hz "$(grid_freq 53 41 2385 1.7 $i)" 1e-10 "$i"; done
if grep -qi nan "$WORK/stdout"; then fail "NaN in output"; fi

case_begin "--modes N: N modes, residuals below 1e-12"
run modes "$WORK/grid.yaml" --modes 4 --format csv
expect_status 0
expect_stdout_has '^mode,kind,omega_rad_s,freq_hz,period_s'
[ "$(grep -c '^[0-9]*,elastic' "$WORK/stdout")" -eq 4 ] || fail "not 4 elastic rows"
for r in 1 2 3 4; do
  res=$(csv_field $r "$(head -1 "$WORK/stdout" | tr , '\n' | grep -n '^residual$' | cut -d: -f1)")
  awk -v x="$res" 'BEGIN { exit !(x < 1e-12) }' || fail "row $r residual $res"
done
expect_near "$(csv_field 3 4)" "$(grid_freq 53 41 2385 1.7 3)" 1e-10 "mode 3 freq_hz"

case_begin "--band A:B: every closed-form mode in the band, Sturm count in the JSON"
lo=$(grid_freq 53 41 2385 1.7 7); hi=$(grid_freq 53 41 2385 1.7 19)
# edges halfway between neighbours: modes 7..18 inside (12 of them)
a=$(awk -v x="$(grid_freq 53 41 2385 1.7 6)" -v y="$lo" 'BEGIN { printf "%.12g", (x + y) / 2 }')
b=$(awk -v x="$(grid_freq 53 41 2385 1.7 18)" -v y="$hi" 'BEGIN { printf "%.12g", (x + y) / 2 }')
run modes "$WORK/grid.yaml" --band "$a:$b" --format json
expect_status 0
expect_number sturm_count 12 0
n=$(grep -c '"mode": ' "$WORK/stdout"); [ "$n" -eq 12 ] || fail "$n modes in the band, want 12"
expect_number freq_hz "$lo" 1e-10 1
expect_number freq_hz "$(grid_freq 53 41 2385 1.7 18)" 1e-10 12

case_begin "table output of the sparse path names the method and leaves out 2173-DOF shapes"
run modes "$WORK/grid.yaml" --modes 3
expect_status 0
expect_stdout_has 'shift-invert Lanczos'
expect_stdout_has 'see --format csv or json'

grid 9 7 1.1e4 0.93 >"$WORK/small.yaml"
case_begin "small model: --sparse agrees with --dense (lowest 6, frequencies and effective masses)"
run modes "$WORK/small.yaml" --modes 6 --dense --format csv
expect_status 0
cp "$WORK/stdout" "$WORK/dense.csv"
run modes "$WORK/small.yaml" --modes 6 --sparse --format csv
expect_status 0
[ "$(grep -c '^[0-9]' "$WORK/stdout")" -eq 6 ] || fail "sparse: not 6 modes"
[ "$(grep -c '^[0-9]' "$WORK/dense.csv")" -eq 6 ] || fail "dense: not 6 modes"
for r in 1 2 3 4 5 6; do
  dense_f=$(grep -v '^#' "$WORK/dense.csv" | sed -n "$((r + 1))p" | cut -d, -f4)
  expect_near "$(csv_field $r 4)" "$dense_f" 1e-10 "mode $r freq_hz"
done
# effective mass: column 7 in the sparse CSV; in the dense one it follows the damped columns if any
de=$(grep -v '^#' "$WORK/dense.csv" | sed -n 2p | cut -d, -f7)
expect_near "$(csv_field 1 7)" "$de" 1e-8 "mode 1 effective mass"

case_begin "small model without options: the dense path as before"
run modes "$WORK/small.yaml" --format json
expect_status 0
if grep -q '"method"' "$WORK/stdout"; then fail "sparse method on a plain small run"; fi
n=$(grep -c '"mode": ' "$WORK/stdout"); [ "$n" -eq 63 ] || fail "$n modes, want all 63"

case_begin "free chain: the rigid-body mode on the sparse path"
awk 'BEGIN { print "masses:"; for (i = 0; i < 50; i++) printf "  - {dof: x%d, m: 0.77}\n", i;
  print "springs:"; for (i = 1; i < 50; i++) printf "  - {between: [x%d, x%d], k: 530}\n", i - 1, i }' >"$WORK/free.yaml"
run modes "$WORK/free.yaml" --modes 3 --sparse --format json
expect_status 0
expect_stdout_has '"kind": "rigid"'
expect_stdout_has '"period_s": null'

case_begin "ARPACK stopped short: exit 1 with the number of converged modes"
run modes "$WORK/grid.yaml" --modes 10 --ncv 12 --max-iter 1
expect_status 1
expect_stdout_empty
expect_stderr_has 'of 10 modes converged'

case_begin "memory refusal: exit 1 with the estimate, nothing written"
export VIBRA_MEMORY_LIMIT_BYTES=10000
run modes "$WORK/grid.yaml" --modes 3
unset VIBRA_MEMORY_LIMIT_BYTES
expect_status 1
expect_stdout_empty
expect_stderr_has 'GB'

case_begin "bad input: exit 2 with a message, nothing on stdout"
for bad in "--modes 0" "--modes -3" "--modes 2.5" "--modes x" "--band 5:2" "--band 2" \
           "--band -1:3" "--modes 3 --band 1:2" "--sparse --dense" "--max-iter 0" \
           "--dense --band 1:2" "--ncv 0" "--dense --ncv 30"; do
  # shellcheck disable=SC2086
  run modes "$WORK/small.yaml" $bad
  [ "$STATUS" -eq 2 ] || fail "'$bad': exit $STATUS, want 2"
  [ -s "$WORK/stdout" ] && fail "'$bad': stdout not empty"
  grep -q 'error' "$WORK/stderr" || fail "'$bad': no error message"
done

case_begin "more modes than DOFs with mass on the sparse path: exit 2"
run modes "$WORK/small.yaml" --modes 63 --sparse
expect_status 2
expect_stderr_has '63 modes'

case_begin "rigid gear meshes on the sparse path: unsupported, exit 2"
run modes "$SRC/examples/branched-marine-drive.yaml" --modes 2 --sparse
expect_status 2
expect_stderr_has 'rigid'

case_begin "massless nodes on the sparse path equal the dense (condensed) modes"
awk 'BEGIN { print "masses:"; for (i = 0; i < 40; i++) printf "  - {dof: x%d, m: %.3f}\n", i, 0.6 + 0.01 * i;
  print "springs:"; print "  - {between: [ground, x0], k: 800}";
  for (i = 1; i < 40; i++) { printf "  - {between: [x%d, h%d], k: %d}\n", i - 1, i, 900 + 7 * i;
    printf "  - {between: [h%d, x%d], k: %d}\n", i, i, 1300 - 5 * i; printf "  - {between: [h%d, ground], k: 40}\n", i } }' >"$WORK/massless.yaml"
run modes "$WORK/massless.yaml" --modes 5 --dense --format csv
expect_status 0
cp "$WORK/stdout" "$WORK/dense.csv"
run modes "$WORK/massless.yaml" --modes 5 --sparse --format json
expect_status 0
expect_stdout_has '"massless": true'
for r in 1 2 3 4 5; do
  dense_f=$(grep -v '^#' "$WORK/dense.csv" | sed -n "$((r + 1))p" | cut -d, -f4)
  expect_number freq_hz "$dense_f" 1e-10 "$r"
done

case_begin "--progress draws on stderr only; stdout stays the JSON"
run modes "$WORK/grid.yaml" --modes 3 --progress --format json
expect_status 0
head -c 1 "$WORK/stdout" | grep -q '{' || fail "stdout does not start with the JSON"
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$WORK/stdout" 2>/dev/null || fail "stdout is not JSON"
run modes "$WORK/grid.yaml" --modes 3 --quiet --format json
expect_status 0
[ -s "$WORK/stderr" ] && fail "--quiet: stderr not empty: $(head -c 200 "$WORK/stderr")"
