# The frame of model.yaml written as springs and masses (same K and M).
name: branched frame, lumped
masses:
  - {dof: base, m: 1250}
  - {dof: floor1, m: 830.5}
  - {dof: floor2, m: 612.25}
  - {dof: arm_a, m: 97.299999999999997}
  - {dof: arm_b, m: 104.8}
  - {dof: tip, m: 41.700000000000003}
springs:
  - {between: [ground, base], k: 3850000}
  - {between: [base, floor1], k: 2410000}
  - {between: [floor1, floor2], k: 1730000}
  - {between: [floor1, arm_a], k: 460000}
  - {between: [floor2, arm_b], k: 515000}
  - {between: [arm_a, tip], k: 220000}
  - {between: [arm_b, tip], k: 190000}
damping:
  modal: 0.02
