# vibra correlate: identified modes (vibra oma on the example's white-noise
# record) against the model they came from, a perturbed test set, bad input.
# Reference: the modes of examples/oma/oma-chain.yaml (5.21232, 11.9638, 16.9677 Hz).
VIBRA=$VIBRA sh "$SRC/examples/oma/make-record.sh" "$WORK/rec" 600 >"$WORK/make.log" 2>&1 ||
  echo "FAIL [setup]: make-record.sh: $(tail -3 "$WORK/make.log")"
MODEL="$SRC/examples/oma/oma-chain.yaml"
"$VIBRA" oma "$WORK/rec/response.csv" --channels m1_disp_m,m2_disp_m,m3_disp_m --band 1:30 \
  --method ssi-cov --format json >"$WORK/ssi.json" 2>"$WORK/oma.err" ||
  echo "FAIL [setup]: vibra oma: $(cat "$WORK/oma.err")"
write_file map.yaml <<'EOF2'
map:
  - {dof: m1_disp_m, model: m1}
  - {dof: m2_disp_m, model: m2}
  - {dof: m3_disp_m, model: m3, sign: 1}
EOF2

# json_list KEY: every `"KEY": value` of stdout, one a line.
json_list() { grep -o "\"$1\": [-+0-9.eEtruefals]*" "$WORK/stdout" | sed 's/.*: //'; }

case_begin "SSI-cov modes against their model: MAC > 0.99 on the diagonal, frequencies within 0.5 %"
run correlate "$MODEL" "$WORK/ssi.json" --map "$WORK/map.yaml" --format json
expect_status 0
json_list model_mode >"$WORK/pm.txt"
[ "$(tr '\n' ' ' <"$WORK/pm.txt")" = "1 2 3 " ] || fail "pairs $(tr '\n' ' ' <"$WORK/pm.txt"), want 1 2 3"
tr -d '\n ' <"$WORK/stdout" | grep -o '"mac":[0-9][-+0-9.eE]*' | sed 's/.*://' >"$WORK/mac.txt"
[ "$(wc -l <"$WORK/mac.txt")" -eq 3 ] || fail "$(wc -l <"$WORK/mac.txt") pair MACs, want 3"
awk '$1 <= 0.99 { bad = 1 } END { exit bad }' "$WORK/mac.txt" || fail "pair MAC <= 0.99: $(cat "$WORK/mac.txt")"
json_list freq_diff_pct | awk '{ d = $1 < 0 ? -$1 : $1; if (d > 0.5) bad = 1 } END { exit bad }' ||
  fail "frequency difference above 0.5 %: $(json_list freq_diff_pct | tr '\n' ' ')"
json_list comac | awk '$1 < 0.99 { bad = 1 } END { exit bad }' || fail "COMAC < 0.99: $(json_list comac | tr '\n' ' ')"
if grep -q '"shared": true' "$WORK/stdout"; then fail "a model mode is shared"; fi

case_begin "table: pairs, MAC matrix and COMAC"
run correlate "$MODEL" "$WORK/ssi.json" --map "$WORK/map.yaml"
expect_status 0
expect_stdout_has '^MAC (test rows, model columns)'
expect_stdout_has '^COMAC over 3 pairs'
expect_stdout_has '^m2_disp_m *m2 '

case_begin "a test set changed at m2: the COMAC of m2 drops, the others stay near 1"
# scale m2's component of mode 1 by -0.3 and add 0.6 to it in mode 2
awk '/"dof": "m2_disp_m"/ { m2 = 1; n++ } m2 && /"re":/ {
       v = $2; sub(/,$/, "", v); v = n == 1 ? -0.3 * v : (n == 2 ? v + 0.6 : v)
       sub(/"re": [^,]*/, "\"re\": " v); m2 = 0 } { print }' "$WORK/ssi.json" >"$WORK/bent.json"
run correlate "$MODEL" "$WORK/bent.json" --map "$WORK/map.yaml" --format json
expect_status 0
json_list comac >"$WORK/comac.txt"
c1=$(sed -n 1p "$WORK/comac.txt"); c2=$(sed -n 2p "$WORK/comac.txt"); c3=$(sed -n 3p "$WORK/comac.txt")
awk -v a="$c1" -v b="$c2" -v c="$c3" 'BEGIN { exit !(b < a - 0.2 && b < c - 0.2) }' ||
  fail "COMAC m1 $c1, m2 $c2, m3 $c3: m2 should drop by more than 0.2"

case_begin "a map with the signs of m2 reversed keeps the pairing but lowers MAC"
sed 's/model: m2}/model: m2, sign: -1}/' "$WORK/map.yaml" >"$WORK/map-neg.yaml"
run correlate "$MODEL" "$WORK/ssi.json" --map "$WORK/map-neg.yaml" --format json
expect_status 0
tr -d '\n ' <"$WORK/stdout" | grep -o '"mac":[0-9][-+0-9.eE]*' | sed 's/.*://' | head -1 >"$WORK/m1.txt"
awk '$1 > 0.9 { bad = 1 } END { exit bad }' "$WORK/m1.txt" || fail "MAC of mode 1 with m2 reversed: $(cat "$WORK/m1.txt")"

case_begin "bad input: exit 2 with the reason"
write_file typo.yaml <<'EOF2'
map:
  - {dof: m1_disp_m, model: m1}
  - {dof: m2_disp_m, model: mm2}
EOF2
run correlate "$MODEL" "$WORK/ssi.json" --map "$WORK/typo.yaml"
expect_status 2; expect_stderr_has "typo.yaml' line 3: map\[2\].model: the model has no DOF 'mm2' (did you mean 'm2'?)"
"$VIBRA" modes "$MODEL" --format json >"$WORK/modes.json"
run correlate "$MODEL" "$WORK/modes.json" --map "$WORK/map.yaml"
expect_status 2; expect_stderr_has 'not an identified-modes file'
write_file other.yaml <<'EOF2'
map:
  - {dof: "1+Z", model: m1}
  - {dof: m2_disp_m, model: m2}
EOF2
run correlate "$MODEL" "$WORK/ssi.json" --map "$WORK/other.yaml"
expect_status 2; expect_stderr_has "'1+Z' is not a DOF of"
run correlate "$MODEL" "$WORK/ssi.json"
expect_status 2; expect_stderr_has '--map'
run correlate "$MODEL" "$WORK/nosuch.json" --map "$WORK/map.yaml"
expect_status 3

case_begin "out of memory: every allocation failing in turn is reported, never a crash"
d="$WORK/alloc-dir"; rm -rf "$d"; mkdir "$d"
(cd "$d" && VIBRA_FAIL_ALLOC=each "$VIBRA" correlate "$MODEL" "$WORK/ssi.json" --map "$WORK/map.yaml" \
  --format json) >/dev/null 2>"$WORK/stderr"
STATUS=$?
expect_status 0
bad=$(grep '^vibra: error:' "$WORK/stderr" | grep -v 'out of memory' | head -1)
[ -z "$bad" ] || fail "a failed allocation reported as: $bad"
grep -q 'out of memory' "$WORK/stderr" || fail "no allocation was made to fail"

case_begin "vibra ema (LSCF) on the three-storey FRFs against examples/three-storey.yaml"
run ema "$SRC/examples/ema/frfs.yaml" --method lscf --format json
cp "$WORK/stdout" "$WORK/ema.json"
write_file ema-map.yaml <<'EOF2'
map:
  - {dof: floor1+X, model: floor1}
  - {dof: floor2+X, model: floor2}
  - {dof: floor3+X, model: floor3}
EOF2
run correlate "$SRC/examples/three-storey.yaml" "$WORK/ema.json" --map "$WORK/ema-map.yaml" --format json
expect_status 0
[ "$(json_list model_mode | tr '\n' ' ')" = "1 2 3 " ] || fail "pairs $(json_list model_mode | tr '\n' ' ')"
tr -d '\n ' <"$WORK/stdout" | grep -o '"mac":[0-9][-+0-9.eE]*' | sed 's/.*://' |
  awk '$1 <= 0.999 { bad = 1 } END { exit bad }' || fail "a pair MAC <= 0.999"
json_list freq_diff_pct | awk '{ d = $1 < 0 ? -$1 : $1; if (d > 0.1) bad = 1 } END { exit bad }' ||
  fail "frequency difference above 0.1 %: $(json_list freq_diff_pct | tr '\n' ' ')"
