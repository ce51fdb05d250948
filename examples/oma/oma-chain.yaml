# A three-mass chain for operational modal analysis (examples/oma/make-record.sh):
# ground - k1 - m1 - k2 - m2 - k3 - m3, modal damping per mode.
# Modes (vibra modes): 5.212, 11.964, 16.968 Hz.
name: oma chain
masses:
  - {dof: m1, m: 2.385}     # kg
  - {dof: m2, m: 1.731}
  - {dof: m3, m: 1.127}
springs:
  - {between: [ground, m1], k: 9.3e3}   # N/m
  - {between: [m1, m2], k: 7.15e3}
  - {between: [m2, m3], k: 4.82e3}
damping:
  modal: [0.0123, 0.0171, 0.0238]
