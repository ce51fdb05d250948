# Batch manifests that the fuzz target fuzz_batch_manifest found (tests/fuzz/regress/
# batch_manifest/): each must end within 20 s with exit 2 and one message naming the
# file and line, and (in the ASan build) without a leak.
REG="$SRC/tests/fuzz/regress/batch_manifest"
run_t() { # run_t ARGS...: run with a time limit
  timeout 20 "$VIBRA" "$@" >"$WORK/stdout" 2>"$WORK/stderr"
  STATUS=$?
  [ "$STATUS" -ne 124 ] || fail "timed out: a hang"
}

case_begin "a YAML manifest with a syntax error: exit 2 naming its line, the parser freed"
run_t batch "$REG/yaml-syntax-error-leak.yaml"
expect_status 2
expect_stdout_empty
expect_stderr_one_line
expect_stderr_has "yaml-syntax-error-leak.yaml' line 3: YAML syntax error"
