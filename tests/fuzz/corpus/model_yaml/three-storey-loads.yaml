# The three-storey shear building of three-storey.yaml under a measured-style
# force history on the roof (table, linear between samples), a blast-like
# half-sine pulse on floor 1 and a 3 Hz rotating unbalance on floor 2.
# Try: vibra simulate examples/three-storey-loads.yaml --duration 5 --dt 0.002 --reaction
#      vibra frf examples/three-storey-loads.yaml --input floor3 --output floor3 --peaks
name: three-storey shear building with loads
masses:
  - {dof: floor1, m: 2.0e5}          # kg
  - {dof: floor2, m: 2.0e5}
  - {dof: floor3, m: 1.0e5}
springs:
  - {between: [ground, floor1], k: 1.8e8, name: storey1}   # N/m
  - {between: [floor1, floor2], k: 1.2e8, name: storey2}
  - {between: [floor2, floor3], k: 0.6e8, name: storey3}
dampers:
  - {between: [ground, floor1], c: 1.0e5}   # N·s/m
damping:
  modal: 0.05
loads:
  - {dof: floor3, table: {file: data/roof-force.csv}}                 # t_s, force_N
  - {dof: floor1, pulse: {shape: half-sine, amplitude: 2.0e5, duration: 0.05, t0: 0.5}}
  - {dof: floor2, unbalance: {me: 5.0, speed_rpm: 180}}               # kg·m, rpm
