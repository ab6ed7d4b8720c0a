#!/usr/bin/env bash
# How far out the ray update should reach (tracker.ray_update): first one
# update against its exact moments by distance, at bearing noises of 1 and
# 2.9 deg (scripts/close_range_update_study.py), then the EKF/UKF toolbox's
# bearings-only demo (tests/references/toolbox_bearings, 1000 runs) with the
# default reach, a fixed reach of 10 std (curvature_at_least=0) and of 3 std,
# then the default against the fixed 10 std on the scenarios, paired per
# realisation on one build (scripts/compare_builds.py; CASES="CONFIG:RUNS[:SEED] ..."
# to change them). Writes docs/data/ray_update_reach.md. INFOSCHED=BINARY runs
# a build of its own (e.g. a copy of build/default, so the tree can be rebuilt
# meanwhile). Run it on an otherwise idle machine: the walls are compared.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=${INFOSCHED:-}
if [ -z "$binary" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
  binary=build/default/bin/infosched
fi
out=${OUT:-results/ray_update_reach}
default_cases="configs/paper/trajectory.yaml:200 configs/horizon/single_observer.yaml:200
  configs/paper/type_orientation.yaml:200 configs/stress/moving_sensor_choice.yaml:40
  configs/stress/heavy_clutter.yaml:400 configs/stress/vanishing_under_platform.yaml:400:5
  configs/stress/mixed.yaml:100 configs/stress/crossing.yaml:100 configs/stress/low_detection.yaml:100
  configs/stress/far_appearance.yaml:40"
case_args=()
for c in ${CASES:-$default_cases}; do case_args+=(--case "$c"); done
toolbox=tests/references/toolbox_bearings
mkdir -p docs/data "$out/toolbox"
{
  for sigma in 1 2.8648; do
    echo "One bearing update of one component (position std 4.4 m), its receiver 3 to 10 prior stds"
    echo "away, bearing noise $sigma deg (scripts/close_range_update_study.py --sigma-deg $sigma: the split"
    echo "unscented update against the exact posterior's moments; position NEES 2 is consistent):"
    echo
    /usr/bin/python3 scripts/close_range_update_study.py --sigma-deg "$sigma" 300 13.2 17.6 22 26.4 33 44
    echo
  done
  echo "The toolbox's bearings-only demo (1000 runs, seed 2; the published UKF figure is 0.113):"
  echo
  echo "| reach | RMSE (mean over runs) | median | worst run | mean NEES |"
  echo "|---|---|---|---|---|"
  /usr/bin/python3 "$toolbox/generate.py" --runs 1000 --seed 2 --out "$out/toolbox" > /dev/null
  for variant in "default:" "10 std:tracker.ray_update.curvature_at_least=0" \
      "3 std:tracker.ray_update.curvature_at_least=0 tracker.ray_update.receiver_within_std=3"; do
    name=${variant%%:*}
    sets=()
    for s in ${variant#*:}; do sets+=(--set "$s"); done
    "$binary" track "$toolbox/config.yaml" --measurements "$out/toolbox/measurements.csv" \
      --out "$out/toolbox/replay" "${sets[@]}" > /dev/null
    /usr/bin/python3 "$toolbox/score.py" --truth "$out/toolbox/truth.csv" --tracks "$out/toolbox/replay/tracks.csv" |
      /usr/bin/python3 -c "import json, sys; r = json.load(sys.stdin); print(f\"| $name | {r['rmse_mean']:.4f} | {r['rmse_median']:.4f} | {r['rmse_max']:.3f} | {r['nees_mean']:.2f} |\")"
  done
  echo
  echo "The default reach (base: 10 std whatever the noise, tracker.ray_update.curvature_at_least=0)"
  echo "on the scenarios; one build, same seeds (scripts/compare_builds.py's tables: base → new)."
  /usr/bin/python3 scripts/compare_builds.py "$binary" "$binary" --out "$out/compare" "${case_args[@]}" \
    --base-set tracker.ray_update.curvature_at_least=0
} > docs/data/ray_update_reach.md.partial
mv docs/data/ray_update_reach.md.partial docs/data/ray_update_reach.md
echo "wrote docs/data/ray_update_reach.md"
