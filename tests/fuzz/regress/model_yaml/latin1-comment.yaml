masses:
  - {dof: a, m: 1.0}   # café
  - {dof: b, m: 2.0}
springs:
  - {between: [ground, a], k: 100}
  - {between: [a, b], k: 50}
