masses:
  - {dof: x, m: 2}
springs:
  - {between: [ground, x], k: 800}
damping:
  rayleigh: {alpha: 0.1, beta: 0.002}
