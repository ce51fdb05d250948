masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: 2.0}
springs:
  - {between: [ground, a], k: &k 100}
  - {between: [a, b], k: *k}
