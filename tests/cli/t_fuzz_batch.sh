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

case_begin "two studies of 6e5 samples: refused before any is sampled (at most 1e6 tasks)"
run_t batch "$REG/studies-too-many-tasks.yaml"
expect_status 2
expect_stderr_one_line
expect_stderr_has "studies-too-many-tasks.yaml' line 3: study: study 'b' brings the manifest to more than 1000000 tasks"

case_begin "1e6 LHS samples of 11 parameters: refused (at most 1e7 values in a study)"
run_t batch "$REG/study-too-many-values.yaml"
expect_status 2
expect_stderr_one_line
expect_stderr_has "study-too-many-values.yaml' line 2: study: 1000000 samples of 11 parameters: more than 1e+07 values"

case_begin "1e7 LHS samples of 10 parameters (a fuzzer timeout): refused at once"
run_t batch "$REG/study-1e7-lhs-timeout.yaml"
expect_status 2
expect_stderr_one_line
expect_stderr_has "study-1e7-lhs-timeout.yaml' line 6: study.samples: must be a whole number from 0 to 1000000"
