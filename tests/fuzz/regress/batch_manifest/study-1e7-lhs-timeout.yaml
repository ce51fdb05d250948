study:
  id: s
  command: modes
  template: t.yaml
  sampling: lhs
  samples: 1e7
  parameters:
    p0: {min: 1, max: 2}
    p1: {min: 1, max: 2}
    p2: {min: 1, max: 2}
    p3: {min: 1, max: 2}
    p4: {min: 1, max: 2}
  # p5: {min: 1, max: 2}
    p6: {min: 1, max: 2}
    p7: {min: 1, max: 2}
    p8: {min: 1, max: 2}
    p9: {min: 1, max: 2}
    p10: {min: 1, max: 2}
