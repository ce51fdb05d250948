# The channels of make-record.sh's response.csv on the DOFs of oma-chain.yaml
# (vibra correlate, docs/correlate.md).
map:
  - {dof: m1_disp_m, model: m1}
  - {dof: m2_disp_m, model: m2}
  - {dof: m3_disp_m, model: m3}
