#!/bin/sh
# A roving-response hammer test of the three-storey shear building
# (examples/three-storey.yaml), simulated with vibra itself: the hammer at
# floor1, accelerometers on every floor along +X. Writes h_floor1.csv,
# h_floor2.csv, h_floor3.csv (accelerance, 0-12 Hz, df 0.01 Hz, the plain
# grid of --no-refine) next to this script; frfs.yaml lists them.
#
#   sh examples/ema/make-frfs.sh            # uses 'vibra' on PATH, or $VIBRA
#   vibra ema examples/ema/frfs.yaml --method circle --geometry examples/ema/geometry.yaml
set -e
here=$(dirname "$0")
vibra=${VIBRA:-vibra}
for f in floor1 floor2 floor3; do
    "$vibra" frf "$here/../three-storey.yaml" --input floor1 --output "$f" --quantity accelerance \
        --from-hz 0 --to-hz 12 --points 1201 --no-refine --write "$here/h_$f.csv"
done
echo "wrote $here/h_floor1.csv $here/h_floor2.csv $here/h_floor3.csv"
