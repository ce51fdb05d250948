masses:
  - {dof: a, m: 1.0}
  - {dof: b, m: 2.0}
springs:
  - {between: [ground, a], k: 100}
loads:
  - {dof: a, table: {file: /dev/zero}}
