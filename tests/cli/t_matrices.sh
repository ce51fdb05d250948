# Models given as whole matrices (matrices: K, M, C from Matrix Market files):
# the example against the same model as springs and masses, bad input rows,
# and a model too large for the dense path refused with the estimate.
EX="$SRC/examples/matrices"

# all "KEY": numbers of a JSON output file, one a line
json_numbers() { grep -o "\"$1\": [-+0-9.eE]*" "$2" | sed 's/.*: //'; }
# same_numbers A B RTOL NAME: two files of numbers, line by line, |a - b| <= RTOL max(|a|, |b|)
same_numbers() {
  [ "$(wc -l <"$1")" -eq "$(wc -l <"$2")" ] && [ -s "$1" ] || { fail "$4: counts differ"; return; }
  paste "$1" "$2" | awk -v r="$3" '{ d = $1 - $2; if (d < 0) d = -d; a = $1 < 0 ? -$1 : $1;
      b = $2 < 0 ? -$2 : $2; if (b > a) a = b; if (d > r * a + 1e-300) { bad = 1; print NR": "$1" vs "$2 } }
      END { exit bad }' >"$WORK/diff" || fail "$4 differ: $(head -3 "$WORK/diff")"
}

case_begin "matrices example: modes equal the springs-and-masses model to 1e-10"
run modes "$EX/model.yaml" --format json
expect_status 0
cp "$WORK/stdout" "$WORK/mat.json"
run modes "$EX/lumped.yaml" --format json
expect_status 0
cp "$WORK/stdout" "$WORK/lumped.json"
for key in omega_rad_s freq_hz zeta participation effective_mass_kg; do
  json_numbers "$key" "$WORK/mat.json" >"$WORK/a"
  json_numbers "$key" "$WORK/lumped.json" >"$WORK/b"
  if [ -s "$WORK/a" ]; then same_numbers "$WORK/a" "$WORK/b" 1e-10 "$key"; fi
done
json_numbers omega_rad_s "$WORK/mat.json" >"$WORK/a"
[ "$(wc -l <"$WORK/a")" -eq 6 ] || fail "expected 6 modes"

case_begin "matrices example: DOF names from names.txt, run from another folder"
run_in "$WORK" modes "$EX/model.yaml"
expect_status 0
expect_stdout_has 'arm_b'
expect_stdout_has 'tip'

case_begin "consistent (non-diagonal) M: modes of a 2-DOF bar against the closed form"
# Two bar elements (EA/L = 3.7e6 N/m, rho A L = 2.3 kg) fixed at one end: K = k[2 -1; -1 1],
# M = m/6 [4 1; 1 2]; det(K - w² M) = 0 gives w² = (k/m) · 6 (4 ∓ sqrt(... )) / 7 (below)
write_file Kc.mtx <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 3
1 1 7.4e6
2 1 -3.7e6
2 2 3.7e6
EOF2
write_file Mc.mtx <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 3
1 1 1.5333333333333333
2 1 0.38333333333333333
2 2 0.76666666666666667
EOF2
write_file bar.yaml <<'EOF2'
matrices: {k: Kc.mtx, m: Mc.mtx}
EOF2
run modes "$WORK/bar.yaml" --format json
expect_status 0
# det([2k - 4mw²/6, -k - mw²/6; -k - mw²/6, k - 2mw²/6]) = 0 with x = m w²/(6k):
# (2 - 4x)(1 - 2x) - (1 + x)² = 0  ->  7x² - 10x + 1 = 0  ->  x = (5 ∓ sqrt(18))/7
w1=$(awk 'BEGIN { k = 3.7e6; m = 2.3; x = (5 - sqrt(18)) / 7; printf "%.17g", sqrt(6 * k * x / m) }')
w2=$(awk 'BEGIN { k = 3.7e6; m = 2.3; x = (5 + sqrt(18)) / 7; printf "%.17g", sqrt(6 * k * x / m) }')
expect_number omega_rad_s "$w1" 1e-12 1
expect_number omega_rad_s "$w2" 1e-12 2
expect_stdout_has '"name": "dof1"'

case_begin "massless DOF (empty row of M) is condensed: same as the lumped model with it"
write_file K3.mtx <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
3 3 5
1 1 5.1e4
2 1 -2.3e4
2 2 6.0e4
3 2 -3.7e4
3 3 3.7e4
EOF2
write_file M3.mtx <<'EOF2'
%%MatrixMarket matrix array real symmetric
3 3
2.5
0
0
0
0
1.25
EOF2
printf 'a\nhub\nb\n' >"$WORK/n3.txt"
write_file m3.yaml <<'EOF2'
matrices: {k: K3.mtx, m: M3.mtx, dofs: n3.txt}
EOF2
write_file l3.yaml <<'EOF2'
masses: [{dof: a, m: 2.5}, {dof: b, m: 1.25}]
springs:
  - {between: [ground, a], k: 2.8e4}
  - {between: [a, hub], k: 2.3e4}
  - {between: [hub, b], k: 3.7e4}
EOF2
run modes "$WORK/m3.yaml" --format json; expect_status 0; cp "$WORK/stdout" "$WORK/a.json"
run modes "$WORK/l3.yaml" --format json; expect_status 0
json_numbers omega_rad_s "$WORK/a.json" >"$WORK/a"
json_numbers omega_rad_s "$WORK/stdout" >"$WORK/b"
same_numbers "$WORK/a" "$WORK/b" 1e-10 omega_rad_s

case_begin "springs and loads may name the matrices' DOFs; an unknown name is refused"
write_file extra.yaml <<'EOF2'
matrices: {k: K.mtx, m: M.mtx, dofs: names.txt}
springs:
  - {between: [tip, ground], k: 1.0e4}
EOF2
cp "$EX/K.mtx" "$EX/M.mtx" "$EX/names.txt" "$WORK/"
run modes "$WORK/extra.yaml" --format json
expect_status 0
write_file typo.yaml <<'EOF2'
matrices: {k: K.mtx, m: M.mtx, dofs: names.txt}
springs:
  - {between: [tipp, ground], k: 1.0e4}
EOF2
run modes "$WORK/typo.yaml"
expect_status 2
expect_stderr_has "typo.yaml' line 3"
expect_stderr_has "'tipp' is not one of the matrices' DOFs"

# Bad input: each row FILE-TO-BREAK CONTENT | expected stderr pieces; exit 2, nothing on stdout.
bad_case() { # bad_case NAME YAML-MATRICES-LINE WANT1 WANT2
  case_begin "bad input: $1"
  printf '%s\n' "$2" >"$WORK/bad.yaml"
  run modes "$WORK/bad.yaml"
  expect_status 2
  expect_stdout_empty
  expect_stderr_has "$3"
  expect_stderr_has "$4"
  expect_stderr_one_line
}
printf 'base\nfloor1\nfloor2\narm_a\narm_b\n' >"$WORK/five.txt"
printf 'base\nfloor1\nfloor2\narm_a\narm_b\ntip\nextra\n' >"$WORK/seven.txt"
printf 'base\nfloor1\nfloor2\nfloor1\narm_b\ntip\n' >"$WORK/dup.txt"
printf 'base\nfloor1 sideways\nfloor2\narm_a\narm_b\ntip\n' >"$WORK/kind.txt"
bad_case "names file shorter than the matrices" "matrices: {k: K.mtx, m: M.mtx, dofs: five.txt}" \
  "five.txt' line 5" "5 DOF names, but"
bad_case "names file longer than the matrices" "matrices: {k: K.mtx, m: M.mtx, dofs: seven.txt}" \
  "seven.txt' line 7" "more DOF names than the 6 rows"
bad_case "duplicate DOF name" "matrices: {k: K.mtx, m: M.mtx, dofs: dup.txt}" \
  "dup.txt' line 4" "'floor1' is defined twice (first on line 2)"
bad_case "bad kind column" "matrices: {k: K.mtx, m: M.mtx, dofs: kind.txt}" \
  "kind.txt' line 2" "translation or rotation"
bad_case "missing matrix file" "matrices: {k: nothere.mtx, m: M.mtx}" "bad.yaml' line 1" \
  "'nothere.mtx' does not exist"
bad_case "missing names file" "matrices: {k: K.mtx, m: M.mtx, dofs: none.txt}" "bad.yaml' line 1" \
  "'none.txt' does not exist"
bad_case "missing m key" "matrices: {k: K.mtx}" "bad.yaml' line 1" "missing key 'm'"
bad_case "misspelt key" "matrices: {k: K.mtx, m: M.mtx, dof: names.txt}" "bad.yaml' line 1" \
  "did you mean 'dofs'"
cat >"$WORK/M5.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
5 5 5
1 1 1
2 2 1
3 3 1
4 4 1
5 5 1
EOF2
bad_case "M size differs from K" "matrices: {k: K.mtx, m: M5.mtx}" "M5.mtx' line 2" \
  "is 5 x 5 but the stiffness matrix"
cat >"$WORK/Kns.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real general
2 2 4
1 1 2.5e4
2 1 -1.2e4
1 2 -1.3e4
2 2 1.2e4
EOF2
cat >"$WORK/M2.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 2
1 1 1.5
2 2 2.5
EOF2
bad_case "non-symmetric K" "matrices: {k: Kns.mtx, m: M2.mtx}" "Kns.mtx' line 4" "not symmetric"
cat >"$WORK/Kok.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 3
1 1 2.5e4
2 1 -1.2e4
2 2 1.2e4
EOF2
cat >"$WORK/Mneg.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 2
1 1 1.5
2 2 -2.5
EOF2
bad_case "negative diagonal of M" "matrices: {k: Kok.mtx, m: Mneg.mtx}" "bad.yaml' line 1" \
  "M(2,2) = -2.5 < 0"
cat >"$WORK/Mind.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 3
1 1 1.5
2 1 2.0
2 2 2.5
EOF2
bad_case "indefinite M (2x2 minor)" "matrices: {k: Kok.mtx, m: Mind.mtx}" "bad.yaml' line 1" \
  "M is indefinite"
cat >"$WORK/Mind3.mtx" <<'EOF2'
%%MatrixMarket matrix array real symmetric
3 3
1
0.9
-0.9
1
0.9
1
EOF2
cat >"$WORK/K3i.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
3 3 3
1 1 1e4
2 2 1e4
3 3 1e4
EOF2
bad_case "indefinite M (Cholesky; every 2x2 minor positive)" "matrices: {k: K3i.mtx, m: Mind3.mtx}" \
  "bad.yaml' line 1" "Cholesky factorisation fails at DOF 'dof3'"
# Above the dense-check size (2000 rows with mass) the Cholesky test is CHOLMOD's:
# tridiagonal M with 1 on the diagonal and 0.9 beside it passes every 2x2 minor
# (0.81 < 1) but has eigenvalues 1 + 1.8 cos(k pi/(n+1)) < 0 for large k.
awk 'BEGIN { n = 2500; print "%%MatrixMarket matrix coordinate real symmetric";
  print n, n, 2 * n - 1; for (i = 1; i <= n; i++) { print i, i, 1; if (i > 1) print i, i - 1, 0.9 } }' \
  >"$WORK/Mind_big.mtx"
awk 'BEGIN { n = 2500; print "%%MatrixMarket matrix coordinate real symmetric";
  print n, n, n; for (i = 1; i <= n; i++) print i, i, 1e4 }' >"$WORK/Kind_big.mtx"
bad_case "indefinite M of 2500 rows (sparse Cholesky; every 2x2 minor positive)" \
  "matrices: {k: Kind_big.mtx, m: Mind_big.mtx}" "bad.yaml' line 1" "not positive definite on its rows with mass"
cat >"$WORK/Mzero.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 0
EOF2
bad_case "zero M" "matrices: {k: Kok.mtx, m: Mzero.mtx}" "bad.yaml' line 1" "zero everywhere"
cat >"$WORK/Mzr.mtx" <<'EOF2'
%%MatrixMarket matrix coordinate real symmetric
2 2 2
1 1 1.5
2 1 0.5
EOF2
bad_case "zero diagonal on a non-empty row of M" "matrices: {k: Kok.mtx, m: Mzr.mtx}" \
  "bad.yaml' line 1" "M(2,2) = 0"
printf '%%%%MatrixMarket matrix coordinate real\n2 2 1\n1 1 1\n' >"$WORK/hdr.mtx"
bad_case "bad banner" "matrices: {k: hdr.mtx, m: M2.mtx}" "hdr.mtx' line 1" "expected '%%MatrixMarket"
printf '%%%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1\n3 1 1\n' >"$WORK/oor.mtx"
bad_case "index out of range" "matrices: {k: oor.mtx, m: M2.mtx}" "oor.mtx' line 4" "row index 3 outside 1..2"
printf '%%%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 1\n2 2 1\n' >"$WORK/cnt.mtx"
bad_case "size line count disagrees" "matrices: {k: cnt.mtx, m: M2.mtx}" "cnt.mtx' line 2" \
  "the size line gives 3 entries but the file holds 2"
printf '%%%%MatrixMarket matrix coordinate pattern symmetric\n2 2 1\n1 1\n' >"$WORK/pat.mtx"
bad_case "pattern matrix" "matrices: {k: pat.mtx, m: M2.mtx}" "pat.mtx' line 1" "no values"
bad_case "matrices with masses" "$(printf 'matrices: {k: Kok.mtx, m: M2.mtx}\nmasses: [{dof: x, m: 1}]')" \
  "bad.yaml' line 2" "cannot add DOFs"

case_begin "a 100 000-DOF matrices model is refused by a dense-only command, with the estimate"
awk 'BEGIN { n = 100000; print "%%MatrixMarket matrix coordinate real symmetric"; print n, n, 2 * n - 1;
  for (i = 1; i <= n; i++) { print i, i, (i < n ? 2 : 1) * 1.5e4; if (i < n) print i + 1, i, -1.5e4 } }' >"$WORK/Kbig.mtx"
awk 'BEGIN { n = 100000; print "%%MatrixMarket matrix coordinate real symmetric"; print n, n, n;
  for (i = 1; i <= n; i++) print i, i, 2.5 }' >"$WORK/Mbig.mtx"
printf 'matrices: {k: Kbig.mtx, m: Mbig.mtx}\n' >"$WORK/big.yaml"
start=$(date +%s)
run estimate "$WORK/big.yaml"
end=$(date +%s)
expect_status 2
expect_stdout_empty
expect_stderr_has "big.yaml' line 1"
expect_stderr_has "3 × n² × 8 B = 240 GB for n = 100000 DOFs"
expect_stderr_has "sparse path"
[ $((end - start)) -le 20 ] || fail "refusal took $((end - start)) s"
# frf takes such a model on its sparse path; without the range it needs
# (--to-hz) it is bad input, and nothing is written
rm -f "$WORK/out.csv"
run frf "$WORK/big.yaml" --input dof1 --output dof7 --write "$WORK/out.csv"
expect_status 2
expect_stderr_has "--to-hz"
[ ! -e "$WORK/out.csv" ] || fail "frf wrote $WORK/out.csv after refusing"
