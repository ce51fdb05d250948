# Single degree of freedom: m = 5 kg on k = 20 N/m, so wn = sqrt(k/m) = 2 rad/s.
name: sdof
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
