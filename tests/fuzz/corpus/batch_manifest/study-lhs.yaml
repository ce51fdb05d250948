# A Latin-hypercube study: the first two natural frequencies of a two-mass chain over
# its first spring (80 to 120 N/m) and first mass (0.8 to 1.2 kg), 16 samples, seeded.
# Run: ./build/vibra batch examples/batch/study.yaml --out study.csv   (see docs/batch.md)
study:
  id: chain
  command: modes
  template: chain.tmpl.yaml
  parameters:
    k1: {min: 80, max: 120}
    m1: {min: 0.8, max: 1.2}
  sampling: lhs
  samples: 16
  seed: 2385
  collect:
    f1_hz: modes[0].freq_hz
    f2_hz: modes[1].freq_hz
