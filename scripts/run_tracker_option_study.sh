#!/usr/bin/env bash
# The tracker's close-range and hypothesis-budget options,
# switched off one at a time, on the stress scenarios and paper B (100
# realisations each, averages from t = 20 s): writes
# docs/data/tracker_options.md. Variants:
#   before     no ray update, uncontested measurements branching, no hypothesis
#              merging, no scan timing
#   default    the tracker's defaults
#   branch     the defaults with uncontested_update: branch
#   no_ray     the defaults with ray_update.enabled: false
#   no_timing  the defaults with scan_timing.enabled: false
#   no_take_back  the defaults with scan_timing.take_back: false
#   RUNS=N   realisations (default 100)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
mkdir -p docs/data
{
  echo "Written by scripts/run_tracker_option_study.sh ($(git rev-parse --short HEAD)); wall times on 2 threads."
  /usr/bin/python3 scripts/compare_tracker_options.py --runs "${RUNS:-100}" --from-s 20 \
    --variant "before=ray_update.enabled:false,uncontested_update:branch,hypothesis_merge_distance:0,scan_timing.enabled:false" \
    --variant "default=" \
    --variant "branch=uncontested_update:branch" \
    --variant "no_ray=ray_update.enabled:false" \
    --variant "no_timing=scan_timing.enabled:false" \
    --variant "no_take_back=scan_timing.take_back:false" \
    configs/paper/trajectory.yaml configs/stress/crossing.yaml configs/stress/mixed.yaml \
    configs/stress/low_detection.yaml configs/stress/vanishing_under_platform.yaml configs/stress/heavy_clutter.yaml
} > docs/data/tracker_options.md
echo "tables in docs/data/tracker_options.md"
