# SDOF with a dashpot, started with a velocity and driven by a harmonic force.
# m = 5 kg, k = 20 N/m: wn = 2 rad/s; c = 2 N*s/m: zeta = c/(2 sqrt(km)) = 0.1.
# Try: vibra simulate examples/sdof-forced.yaml --duration 30 --dt 0.01 --method analytic
name: forced sdof
masses:
  - {dof: x, m: 5.0}
springs:
  - {between: [ground, x], k: 20.0}
dampers:
  - {between: [ground, x], c: 2.0}
loads:
  - {dof: x, harmonic: {amplitude: 1.0, freq_hz: 0.25, phase_deg: 0}}   # N, Hz
initial:
  - {dof: x, x: 0.0, v: 0.02}                                            # m, m/s
