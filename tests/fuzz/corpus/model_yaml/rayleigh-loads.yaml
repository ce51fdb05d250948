name: two storeys
masses:
  - {dof: a, m: 1.5e3}
  - {dof: b, J: 2.25}
springs:
  - {between: [ground, a], k: 2.4e6, name: s1}
  - {between: [a, c], k: 1.3e6}
  - {between: [c, b], shaft: [{G: 8.0e10, d: 0.05, L: 0.7}, {G: 8.0e10, d: 0.04, L: 0.3, d_inner: 0.01}]}
dampers:
  - {between: [ground, a], c: 3.5e2}
damping:
  rayleigh: {zeta: 0.03, freqs_hz: [2.5, 17.0]}
  loss_factor: 0.01
loads:
  - {dof: a, harmonic: {amplitude: 1.0e3, freq_hz: 2.0, phase_deg: 30}}
  - {dof: a, step: {amplitude: 500, t0: 1.0}}
  - {dof: a, ramp: {rate: 100, t0: 0, t1: 2}}
  - {dof: a, impulse: {magnitude: 10}}
  - {dof: a, pulse: {shape: triangular, amplitude: 1.0e3, duration: 0.05}}
  - {dof: a, unbalance: {me: 0.002, speed_rpm: 3000}}
  - {ground_acceleration: {file: data/ground-accel.csv, scale: 9.81}}
initial:
  - {dof: a, x: 0.01, v: 0.0}
