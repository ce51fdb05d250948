study:
  id: g
  command: modes
  template: chain.tmpl.yaml
  parameters:
    k1: {min: 50, max: 150, n: 3}
    m1: {values: [1, 2.385]}
  sampling: grid
  collect: {f1_hz: "modes[0].freq_hz", f2_hz: "modes[1].freq_hz"}
