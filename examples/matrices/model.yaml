# A model given as whole matrices (Matrix Market files), the way a large
# finite-element model exported from elsewhere comes in. Try:
#   vibra modes examples/matrices/model.yaml
# The same frame as springs and masses is lumped.yaml; both give the same modes.
name: branched frame from matrices
matrices:
  k: K.mtx        # stiffness, N/m
  m: M.mtx        # mass, kg
  dofs: names.txt # one DOF name a line
damping:
  modal: 0.02
