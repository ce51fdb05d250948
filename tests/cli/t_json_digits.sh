# JSON numbers in the shortest round-trip digits (vibra/base/numconv.h, issue 15):
# every number of `modes --format json` reads back to the same double as the
# same quantity in the CSV, which is still written with %.17g (the old JSON
# digits), and is never longer.
write_file chain.yaml <<'YAML'
name: chain of 30 masses, high-entropy values
masses:
YAML
i=1
while [ $i -le 30 ]; do
  echo "  - {dof: m$i, m: $(awk -v i=$i 'BEGIN { printf "%.6g", 2.385 + 0.731 * sin(1.3 * i) }')}" >>"$WORK/chain.yaml"
  i=$((i + 1))
done
echo "springs:" >>"$WORK/chain.yaml"
echo "  - {between: [ground, m1], k: 1234.5}" >>"$WORK/chain.yaml"
i=2
while [ $i -le 30 ]; do
  echo "  - {between: [m$((i - 1)), m$i], k: $(awk -v i=$i 'BEGIN { printf "%.7g", 987.6 + 311 * cos(0.7 * i) }')}" >>"$WORK/chain.yaml"
  i=$((i + 1))
done

case_begin "modes JSON numbers equal the %.17g CSV's bit for bit, and are no longer"
run modes "$WORK/chain.yaml" --format csv
expect_status 0
cp "$WORK/stdout" "$WORK/modes.csv"
run modes "$WORK/chain.yaml" --format json
expect_status 0
# JSON: per mode, the keys that are CSV columns, in the CSV's column order.
awk -F'"' '/"mode": / { if (row != "") print row; row = "" }
  /"(omega_rad_s|freq_hz|period_s|zeta|participation|effective_mass_kg|m[0-9]+)": -?[0-9]/ {
    v = $3; sub(/^: /, "", v); sub(/,$/, "", v); row = row (row == "" ? "" : " ") $2 "=" v }
  END { if (row != "") print row }' "$WORK/stdout" >"$WORK/json.txt"
n=$(wc -l <"$WORK/json.txt")
[ "$n" -eq 30 ] || fail "$n modes in the JSON, want 30"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { c = $i; sub(/^shape_/, "", c); col[c] = i }; next }
  FNR == NR { for (c in col) csv[NR - 1, c] = $(col[c]); next }
  { for (i = 1; i <= NF; i++) {
      split($i, kv, "="); want = csv[FNR, kv[1]]
      if (want == "") { print "no CSV column " kv[1]; bad++; continue }
      if (kv[2] + 0 != want + 0) { print "mode " FNR " " kv[1] ": json " kv[2] " csv " want; bad++ }
      if (length(kv[2]) > length(want)) { print "longer: " kv[2] " vs " want; bad++ }
      checked++ } }
  END { if (checked < 900) { print "only " checked " numbers compared"; bad++ }
        exit bad > 0 }' FS=, "$WORK/modes.csv" FS=' ' "$WORK/json.txt" >"$WORK/diff.txt" ||
  fail "$(head -5 "$WORK/diff.txt")"
