# vibra oma: modes of a simulated white-noise response (examples/oma), formats,
# figure and report, bad input. Reference: the modes of examples/oma/oma-chain.yaml
# (vibra modes: 5.21232, 11.9638, 16.9677 Hz; modal damping 0.0123, 0.0171, 0.0238);
# tolerances for a 600 s record in tests/data/README.md, "Operational modal analysis".
VIBRA=$VIBRA sh "$SRC/examples/oma/make-record.sh" "$WORK/rec" 600 >"$WORK/make.log" 2>&1 ||
  echo "FAIL [setup]: make-record.sh: $(tail -3 "$WORK/make.log")"
REC="$WORK/rec/response.csv"
CH=m1_disp_m,m2_disp_m,m3_disp_m

# nth_number KEY N: the Nth `"KEY": number` of stdout.
nth_number() { grep -o "\"$1\": [-+0-9.eE]*" "$WORK/stdout" | sed -n "${2}p" | sed 's/.*: //'; }
no_nan() { if grep -qi 'nan\|inf' "$WORK/stdout"; then fail "NaN or Inf in the output"; fi; }

case_begin "ssi-cov: the three modes, frequencies within 0.5 %, damping within 20 %, MAC shapes"
run oma "$REC" --channels "$CH" --band 1:30 --method ssi-cov --format json
expect_status 0
expect_stdout_has '"method": "ssi-cov"'
tr -d '\n ' <"$WORK/stdout" | grep -q '"dofs":\["m1_disp_m","m2_disp_m","m3_disp_m"\]' ||
  fail "dofs are not the channel names"
expect_stdout_has '"stabilisation"'
expect_stdout_has '"status": "stable"'
expect_stdout_has '"auto_mac"'
n=$(grep -c '"mpc"' "$WORK/stdout"); [ "$n" -eq 3 ] || fail "$n modes, want 3"
expect_near "$(nth_number freq_hz 1)" 5.21232 0.005 f1
no_nan
# the modes' frequencies come first in each mode object: take them from "modes" on
tr -d '\n ' <"$WORK/stdout" | sed 's/"stabilisation".*//' | grep -o '"freq_hz":[-+0-9.eE]*' |
  sed 's/.*://' >"$WORK/f.txt"
tr -d '\n ' <"$WORK/stdout" | sed 's/"stabilisation".*//' | grep -o '"zeta":[-+0-9.eE]*' |
  sed 's/.*://' >"$WORK/z.txt"
expect_near "$(sed -n 2p "$WORK/f.txt")" 11.9638 0.005 f2
expect_near "$(sed -n 3p "$WORK/f.txt")" 16.9677 0.005 f3
expect_near "$(sed -n 1p "$WORK/z.txt")" 0.0123 0.20 zeta1
expect_near "$(sed -n 2p "$WORK/z.txt")" 0.0171 0.20 zeta2
expect_near "$(sed -n 3p "$WORK/z.txt")" 0.0238 0.20 zeta3

case_begin "efdd (default): frequencies within 1 %, damping within 30 %"
run oma "$REC" --channels "$CH" --band 1:30 --format json
expect_status 0
expect_stdout_has '"method": "efdd"'
if grep -q '"stabilisation"' "$WORK/stdout"; then fail "FDD output has a stabilisation diagram"; fi
n=$(grep -c '"mpc"' "$WORK/stdout"); [ "$n" -eq 3 ] || fail "$n modes, want 3"
expect_near "$(nth_number freq_hz 1)" 5.21232 0.01 f1
expect_near "$(nth_number freq_hz 2)" 11.9638 0.01 f2
expect_near "$(nth_number freq_hz 3)" 16.9677 0.01 f3
expect_near "$(nth_number zeta 1)" 0.0123 0.30 zeta1
expect_near "$(nth_number zeta 3)" 0.0238 0.30 zeta3
no_nan

case_begin "fdd table: one row per mode and the auto-MAC"
run oma "$REC" --channels "$CH" --band 1:30 --method fdd --nfft 1024
expect_status 0
expect_stdout_has '^# fdd, band 1:30 Hz, 3 channels, 3 modes'
expect_stdout_has '^auto-MAC'
no_nan

case_begin "--modes keeps the highest peaks"
run oma "$REC" --channels "$CH" --band 1:30 --method fdd --modes 1 --format json
expect_status 0
n=$(grep -c '"mpc"' "$WORK/stdout"); [ "$n" -eq 1 ] || fail "$n modes, want 1"

case_begin "--plot and --report"
run oma "$REC" --channels "$CH" --band 1:30 --method ssi-cov --plot "$WORK/s.svg" --report "$WORK/r.html"
if grep -q "PLplot" "$WORK/stderr"; then expect_status 2; else
  expect_status 0
  [ -s "$WORK/s.svg" ] || fail "no plot written"
  grep -q "Operational modal analysis" "$WORK/r.html" || fail "no OMA section in the report"
  grep -q "<svg" "$WORK/r.html" || fail "no figure in the report"
  grep -q "Auto-MAC" "$WORK/r.html" || fail "no auto-MAC table in the report"
fi
run oma "$REC" --channels "$CH" --band 1:30 --method efdd --plot "$WORK/f.svg"
if ! grep -q "PLplot" "$WORK/stderr"; then
  expect_status 0; [ -s "$WORK/f.svg" ] || fail "no singular-value figure written"; fi

case_begin "bad input: exit 2 with the reason"
run oma "$REC" --channels m1_disp_m
expect_status 2; expect_stderr_has 'at least 2 channels'
run oma "$REC" --channels "$CH" --band 20.001:20.002
expect_status 2; expect_stderr_has 'spectral lines'
run oma "$REC" --channels "$CH" --band 1:80
expect_status 2; expect_stderr_has 'Nyquist'
run oma "$REC" --channels m1_disp_m,nosuch
expect_status 2; expect_stderr_has 'nosuch'
run oma "$REC" --band 3:1
expect_status 2; expect_stderr_has 'band'
run oma "$REC" --method pca
expect_status 2
run oma "$REC" --nfft 0
expect_status 2
run oma "$WORK/none.csv"
expect_status 3
run oma
expect_status 2
expect_stdout_empty

case_begin "out of memory: every allocation failing in turn is reported, never a crash"
head -n 6003 "$REC" >"$WORK/short.csv"   # 60 s
for m in efdd ssi-cov; do
  d="$WORK/alloc-$m"; rm -rf "$d"; mkdir "$d"
  (cd "$d" && VIBRA_FAIL_ALLOC=each "$VIBRA" oma "$WORK/short.csv" --channels "$CH" --band 1:30 \
    --method $m --nfft 512 --order-max 12 --format json) >/dev/null 2>"$WORK/stderr"
  STATUS=$?
  expect_status 0
  bad=$(grep '^vibra: error:' "$WORK/stderr" | grep -v 'out of memory' | head -1)
  [ -z "$bad" ] || fail "$m: a failed allocation reported as: $bad"
  grep -q 'out of memory' "$WORK/stderr" || fail "$m: no allocation was made to fail"
done

case_begin "UFF 58 input: the same modes as from the CSV (5 significant digits in the file)"
head -n 12003 "$REC" >"$WORK/r120.csv"
sh "$SRC/examples/oma/csv-to-uff58.sh" "$WORK/r120.csv" >"$WORK/r120.uff"
run oma "$WORK/r120.csv" --channels "$CH" --band 1:30 --method ssi-cov --format json
f_csv=$(nth_number freq_hz 1); z_csv=$(nth_number zeta 1)
run oma "$WORK/r120.uff" --band 1:30 --method ssi-cov --format json
expect_status 0
tr -d '\n ' <"$WORK/stdout" | grep -q '"dofs":\["m1_disp_m","m2_disp_m","m3_disp_m"\]' ||
  fail "UFF channels are not named after their ID lines"
expect_near "$(nth_number freq_hz 1)" "$f_csv" 1e-3 "f1 from UFF"
expect_near "$(nth_number zeta 1)" "$z_csv" 1e-2 "zeta1 from UFF"
