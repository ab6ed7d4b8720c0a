#!/usr/bin/env bash
# The main job: set up, build, and run both paper experiments
# (configs/paper/*.yaml, 200 realisations each) with results and plots under
# results/. Each run prints its table at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default > /dev/null
cmake --build --preset default
for config in type_orientation trajectory; do
  echo
  echo "== configs/paper/${config}.yaml"
  build/default/bin/infosched run "configs/paper/${config}.yaml" --out "results/${config}"
  echo "plots: results/${config}/rms.png, ospa.png, cardinality.png"
done
