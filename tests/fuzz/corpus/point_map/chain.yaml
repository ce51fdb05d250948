# The channels of make-record.sh's response.csv on the DOFs of oma-chain.yaml
# (vibra correlate, docs/correlate.md).
map:
  - {dof: a, model: m1}
  - {dof: b, model: m2}
  - {dof: c, model: m3}
