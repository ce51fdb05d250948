# vibra modes on bad models: exit 2 (3 unreadable), one stderr line naming
# file, line and key, nothing on stdout. (issue 2, item 8)
bad_case() { # bad_case NAME STATUS STDERR-PATTERN  (model text on stdin)
  case_begin "$1"
  write_file bad.yaml
  run modes "$WORK/bad.yaml"
  expect_status "$2"
  expect_stdout_empty
  expect_stderr_one_line
  expect_stderr_has "$3"
}

bad_case "YAML syntax error" 2 "bad.yaml' line 3" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: [2.0}
EOF2

bad_case "unknown key" 2 "line 4: springs\[1\].kk: unknown key 'kk'" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, a], kk: 10}
EOF2

bad_case "unknown top-level key" 2 "line 1: mases: unknown key" <<'EOF2'
mases:
  - {dof: a, m: 1.0}
EOF2

bad_case "missing m" 2 "line 2: masses\[1\]: missing key 'm'" <<'EOF2'
masses:
  - {dof: a}
springs:
  - {between: [ground, a], k: 10}
EOF2

bad_case "missing k" 2 "line 4: springs\[1\].k: missing key 'k'" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, a]}
EOF2

bad_case "missing c" 2 "line 6: dampers\[1\].c: missing key 'c'" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, a], k: 10}
dampers:
  - {between: [ground, a]}
EOF2

bad_case "not a number" 2 "line 4: springs\[1\].k: 'ten' is not a finite number" <<'EOF2'
masses:
  - {dof: a, m: 1.0}
springs:
  - {between: [ground, a], k: ten}
EOF2

bad_case "trailing garbage in a number" 2 "line 2: masses\[1\].m: '1.5kg' is not a finite number" <<'EOF2'
masses:
  - {dof: a, m: 1.5kg}
springs:
  - {between: [ground, a], k: 10}
EOF2

bad_case "NaN" 2 "line 2: masses\[1\].m: 'nan' is not a finite number" <<'EOF2'
masses:
  - {dof: a, m: nan}
springs:
  - {between: [ground, a], k: 10}
EOF2

bad_case "Inf" 2 "line 4: springs\[1\].k: '.inf' is not a finite number" <<'EOF2'
masses:
  - {dof: a, m: 1}
springs:
  - {between: [ground, a], k: .inf}
EOF2

bad_case "zero mass" 2 "line 2: masses\[1\].m: must be > 0" <<'EOF2'
masses:
  - {dof: a, m: 0}
springs:
  - {between: [ground, a], k: 10}
EOF2

bad_case "negative mass" 2 "line 3: masses\[2\].m: must be > 0" <<'EOF2'
masses:
  - {dof: a, m: 1}
  - {dof: b, m: -2}
springs:
  - {between: [ground, a], k: 10}
  - {between: [a, b], k: 10}
EOF2

bad_case "spring naming a DOF nothing else names" 2 "line 5: .*'flor2'.*typo" <<'EOF2'
masses:
  - {dof: floor1, m: 1}
springs:
  - {between: [ground, floor1], k: 10}
  - {between: [floor1, flor2], k: 10}
EOF2

bad_case "DOF defined twice" 2 "line 3: masses\[2\].dof: DOF 'a' is defined twice (first on line 2)" <<'EOF2'
masses:
  - {dof: a, m: 1}
  - {dof: a, m: 2}
springs:
  - {between: [ground, a], k: 10}
EOF2

bad_case "spring from a DOF to itself" 2 "line 4: spring between 'a' and 'a': both ends are the same DOF" <<'EOF2'
masses:
  - {dof: a, m: 1}
springs:
  - {between: [a, a], k: 10}
EOF2

bad_case "empty model file" 2 "no model: the file is empty or holds only comments" </dev/null

bad_case "model with no DOFs" 2 "the model is empty" <<'EOF2'
name: nothing here
EOF2

bad_case "rotational DOF joined to a translational one" 2 "line 6: spring between 'rotor' and 'cart': joins a rotational DOF to a translational one" <<'EOF2'
masses:
  - {dof: rotor, J: 0.5}
  - {dof: cart, m: 2}
springs:
  - {between: [ground, cart], k: 10}
  - {between: [rotor, cart], k: 10}
EOF2

bad_case "shaft on a translational DOF" 2 "line 4: .*torsional shaft cannot join a translational DOF" <<'EOF2'
masses:
  - {dof: cart, m: 2}
springs:
  - {between: [ground, cart], shaft: {G: 79e9, d: 0.01, L: 1}}
EOF2

bad_case "modal damping list of the wrong length" 2 "line 6: damping.modal: modal damping lists 2 ratios but the model has 1 modes" <<'EOF2'
masses:
  - {dof: a, m: 1}
springs:
  - {between: [ground, a], k: 10}
damping:
  modal: [0.02, 0.03]
EOF2

case_begin "file that cannot be read exits 3"
run modes "$WORK/does-not-exist.yaml"
expect_status 3
expect_stdout_empty
expect_stderr_one_line
expect_stderr_has "does-not-exist.yaml': cannot open"
