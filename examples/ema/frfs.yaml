# The FRF set of make-frfs.sh: responses on floors 1-3 along +X, the hammer
# at floor1 along +X (reference_direction defaults to direction).
quantity: accelerance
frfs:
  - {file: h_floor1.csv, point: floor1, direction: +X, reference: floor1}
  - {file: h_floor2.csv, point: floor2, direction: +X, reference: floor1}
  - {file: h_floor3.csv, point: floor3, direction: +X, reference: floor1}
