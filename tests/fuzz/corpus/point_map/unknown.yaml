map:
  - {dof: x, model: m4}
