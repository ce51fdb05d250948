tasks:
  - id: "q,1"
    command: rspec
    input: /abs/rec.csv
    options: "--periods '0.1:2:3' --damping 0.05 \"a b\" c\\ d"
study:
  - id: mc
    command: frf
    template: t.yaml
    options: [--input, a, --output, b]
    sampling: monte-carlo
    samples: 3
    seed: 7
    parameters:
      k: {min: 1.5, max: 2.385}
    collect: {peak: "peaks[0].amplitude"}
  - id: g
    command: modes
    template: t.yaml
    parameters:
      m: {values: [1, 2.5, 3]}
      k: {min: 1, max: 2, n: 3}
