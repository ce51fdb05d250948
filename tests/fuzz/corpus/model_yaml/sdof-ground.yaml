# SDOF on a shaking ground: a short synthetic acceleration record in g (scaled
# to m/s^2). The response is the motion relative to the ground.
# Try: vibra simulate examples/sdof-ground.yaml --duration 4 --dt 0.005 --reaction
name: sdof on a shaking ground
masses:
  - {dof: x, m: 1000.0}              # kg
springs:
  - {between: [ground, x], k: 3.95e5}   # N/m: fn = 3.16 Hz
dampers:
  - {between: [ground, x], c: 1.26e3}   # zeta = 0.01
loads:
  - {ground_acceleration: {file: data/ground-accel.csv, scale: 9.81}}
