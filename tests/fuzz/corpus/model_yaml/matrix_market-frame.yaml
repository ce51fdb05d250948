# a model of whole matrices (examples/matrices/)
matrices: {k: matrices/K.mtx, m: matrices/M.mtx, dofs: matrices/names.txt}
springs:
  - {between: [tip, ground], k: 1.0e4}
damping: {rayleigh: {alpha: 0.1, beta: 1e-4}}
