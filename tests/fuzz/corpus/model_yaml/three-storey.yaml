# Three-storey shear building (floor masses lumped, storey stiffnesses k).
name: three-storey shear building
masses:
  - {dof: floor1, m: 2.0e5}          # kg
  - {dof: floor2, m: 2.0e5}
  - {dof: floor3, m: 1.0e5}
springs:
  - {between: [ground, floor1], k: 1.8e8}   # N/m
  - {between: [floor1, floor2], k: 1.2e8}
  - {between: [floor2, floor3], k: 0.6e8}
dampers:
  - {between: [ground, floor1], c: 1.0e5}   # N·s/m
damping:
  modal: 0.05        # 5 % in every mode, added to the dampers above
