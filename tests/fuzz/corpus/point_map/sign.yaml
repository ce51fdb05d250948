map:
  - {dof: "1+Z", model: m2, sign: -1}
