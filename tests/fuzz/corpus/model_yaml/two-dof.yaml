# Two equal masses between three equal springs (ground - k - m1 - k - m2 - k - ground).
# Closed form: w1 = sqrt(k/m) = 10 rad/s (in phase), w2 = sqrt(3k/m) (out of phase).
name: two-dof chain
masses:
  - {dof: x1, m: 1.0}
  - {dof: x2, m: 1.0}
springs:
  - {between: [ground, x1], k: 100.0}
  - {between: [x1, x2], k: 100.0}
  - {between: [x2, ground], k: 100.0}
