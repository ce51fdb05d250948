#!/bin/sh
# fleet-demo.sh: a season of a synthetic plant through the measurement store:
# generate (tests/cli/fleet_synth.py, seeded), store init, import, alarms, the
# envelope trend of the failing bearing, and the fleet report.
#
# usage: sh examples/fleet/fleet-demo.sh [OUT_DIR] [VIBRA]
# (run from the source tree; OUT_DIR must not exist, default ./fleet-demo;
# needs python3 with numpy)
set -eu
out=${1:-fleet-demo}
vibra=${2:-./build/vibra}
src=$(cd "$(dirname "$0")/../.." && pwd)
[ ! -e "$out" ] || { echo "fleet-demo: '$out' exists; give a new folder" >&2; exit 2; }
py=""
for p in python3 /usr/bin/python3; do
  if "$p" -c 'import numpy' 2>/dev/null; then py=$p; break; fi
done
[ -n "$py" ] || { echo "fleet-demo: needs python3 with numpy (python3-numpy)" >&2; exit 2; }
"$py" "$src/tests/cli/fleet_synth.py" "$out/plant" --seed 16
"$vibra" store init "$out/plant.db" --route "$out/plant/route.yaml"
"$vibra" store import "$out/plant.db" "$out/plant" --pattern '{machine}/{point}/{taken}.csv'
"$vibra" alarms "$out/plant.db"
"$vibra" trend "$out/plant.db" --machine pump-3 --point DE-H --quantity envelope_bpfo \
  --plot "$out/envelope_bpfo.svg" >/dev/null
"$vibra" report "$out/plant.db" -o "$out/plant.html"
echo "fleet-demo: the design is in $out/plant/truth.json; open $out/plant.html"
