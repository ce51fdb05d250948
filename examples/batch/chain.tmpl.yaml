# Template of examples/batch/study.yaml: the two-dof chain of examples/two-dof.yaml with
# its first spring k1 (N/m) and first mass m1 (kg) left as placeholders (dollar sign, braces).
name: two-dof chain (study)
masses:
  - {dof: x1, m: ${m1}}
  - {dof: x2, m: 1.0}
springs:
  - {between: [ground, x1], k: ${k1}}
  - {between: [x1, x2], k: 100.0}
  - {between: [x2, ground], k: 100.0}
