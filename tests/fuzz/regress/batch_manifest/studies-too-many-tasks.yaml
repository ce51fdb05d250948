study:
  - {id: a, command: modes, template: t.yaml, sampling: monte-carlo, samples: 6e5, parameters: {k: {min: 1, max: 2}}}
  - {id: b, command: modes, template: t.yaml, sampling: lhs, samples: 6e5, parameters: {k: {min: 1, max: 2}}}
