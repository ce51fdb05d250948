# Helpers for the CLI tests (sourced by run.sh). A case:
#   case_begin "modes of the SDOF example"
#   run modes "$SRC/examples/sdof.yaml" --format json
#   expect_status 0
#   expect_stdout_has '"omega_rad_s": 2'
#   expect_number omega_rad_s 2 1e-12      # first JSON/CSV "key": value, relative tolerance
# Files: $WORK is a fresh temporary directory per file.
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
CASE=""
CASE_FAILED=0
FAILED=0
case_end() {
  [ -n "$CASE" ] || return 0
  if [ "$CASE_FAILED" -eq 0 ]; then echo "ok $CASE"; else FAILED=$((FAILED + 1)); fi
  CASE=""
}
case_begin() { case_end; CASE=$1; CASE_FAILED=0; }
fail() { echo "FAIL [$CASE]: $*"; CASE_FAILED=1; }
summary() { [ "$FAILED" -eq 0 ]; }
run() {
  "$VIBRA" "$@" >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
}
run_in() { # run_in DIR ARGS...: run with DIR as the working directory
  d=$1; shift
  (cd "$d" && "$VIBRA" "$@") >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
}
expect_status() {
  [ "$STATUS" -eq "$1" ] || fail "exit status $STATUS, want $1; stderr: $(head -c 300 "$WORK/stderr")"
}
expect_stdout_empty() { [ ! -s "$WORK/stdout" ] || fail "stdout not empty: $(head -c 200 "$WORK/stdout")"; }
expect_stdout_has() { grep -q -- "$1" "$WORK/stdout" || fail "stdout lacks '$1'"; }
expect_stderr_has() { grep -q -- "$1" "$WORK/stderr" || fail "stderr lacks '$1': $(head -c 300 "$WORK/stderr")"; }
expect_stderr_one_line() {
  n=$(wc -l <"$WORK/stderr"); [ "$n" -eq 1 ] || fail "stderr has $n lines, want 1: $(cat "$WORK/stderr")"
}
# expect_number KEY WANT RTOL [NTH]: the NTH (default 1) `"KEY": number` in stdout.
expect_number() {
  nth=${4:-1}
  got=$(grep -o "\"$1\": [-+0-9.eE]*" "$WORK/stdout" | sed -n "${nth}p" | sed 's/.*: //')
  [ -n "$got" ] || { fail "no \"$1\" number in stdout"; return; }
  awk -v g="$got" -v w="$2" -v r="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w;
      exit !(d <= r * a + 1e-300) }' || fail "$1 = $got, want $2 (rtol $3)"
}
# write_file NAME <<EOF ... EOF: a file in $WORK; prints nothing.
write_file() { cat >"$WORK/$1"; }
# csv_field ROW COL: field COL of data row ROW of stdout (1-based; '#' lines and the header skipped).
csv_field() { grep -v '^#' "$WORK/stdout" | sed -n "$(($1 + 1))p" | cut -d, -f"$2"; }
# expect_near GOT WANT RTOL NAME: |GOT - WANT| <= RTOL |WANT|.
expect_near() {
  awk -v g="$1" -v w="$2" -v r="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w;
    exit !(g != "" && d <= r * a + 1e-300) }' || fail "$4 = $1, want $2 (rtol $3)"
}

# same_csv A B RTOL: every number of A's data rows (comment lines skipped) within
# RTOL·(column max) of B's, the headers and row counts equal; phases compared modulo 360.
same_csv() {
  grep -v '^#' "$1" >"$WORK/a.csv"; grep -v '^#' "$2" >"$WORK/b.csv"
  [ "$(head -1 "$WORK/a.csv")" = "$(head -1 "$WORK/b.csv")" ] || { fail "headers differ"; return; }
  [ "$(wc -l <"$WORK/a.csv")" -eq "$(wc -l <"$WORK/b.csv")" ] || { fail "row counts differ"; return; }
  paste -d, "$WORK/a.csv" "$WORK/b.csv" | awk -F, -v r="$3" 'NR == 1 { for (i = 1; i <= NF; i++)
      ph[i] = $i ~ /phase/ }
    NR > 1 {
      n = NF / 2
      for (i = 1; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d
        if (ph[i] && 360 - d < d) d = 360 - d  # +180 and -180 are one phase
        if (d > e[i]) e[i] = d
        a = $(i + n); if (a < 0) a = -a; if (a > m[i]) m[i] = a }
      if (n > nc) nc = n }
    END { bad = 0; for (i = 1; i <= nc; i++) if (e[i] > r * m[i] + 1e-300) { bad = 1
          printf "column %d: max difference %g of max %g\n", i, e[i], m[i] }
        exit bad }' >"$WORK/diff" || fail "sparse and dense differ: $(cat "$WORK/diff")"
}
