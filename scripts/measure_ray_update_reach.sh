#!/usr/bin/env bash
# How far out the ray update should reach: first one update against its
# exact moments by distance (scripts/close_range_update_study.py), then the
# tracker's ray update where
# the receiver lies within 3 standard deviations of a component (the earlier
# default) against REACHES (default "6 10"), each by `run --set
# tracker.ray_update.receiver_within_std=R` on one build, paired per
# realisation on the hard cases (scripts/compare_builds.py's) and the
# single-observer problem (CASES="..." to change them, e.g.
# CASES="configs/stress/mixed.yaml:100"). Writes
# docs/data/ray_update_reach.md. INFOSCHED=BINARY runs a build of its own
# (e.g. a copy of build/default, so the tree can be rebuilt meanwhile).
# Run it on an otherwise idle machine: the walls are compared.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=${INFOSCHED:-}
if [ -z "$binary" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
  binary=build/default/bin/infosched
fi
out=${OUT:-results/ray_update_reach}
reaches=${REACHES:-6 10}
# compare_builds.py's hard cases, and the single-observer planner problem,
# where the prior's near-range components hold the observer at 6-10 std.
default_cases="configs/stress/vanishing_under_platform.yaml:400:5 configs/stress/vanishing_under_platform.yaml:400:6
  configs/stress/vanishing_under_platform.yaml:400:8 configs/stress/heavy_clutter.yaml:400 configs/stress/mixed.yaml:100
  configs/stress/low_detection.yaml:100 configs/stress/crossing.yaml:100 configs/paper/trajectory.yaml:200
  configs/horizon/single_observer.yaml:200"
case_args=()
for c in ${CASES:-$default_cases}; do case_args+=(--case "$c"); done
mkdir -p docs/data
{
  echo "One bearing update of one component, its receiver 3, 5, 6 and 10 prior stds away"
  echo "(scripts/close_range_update_study.py 300 13.2 22 26.4 44: the split unscented"
  echo "update against the exact posterior's moments; position NEES 2 is consistent):"
  echo
  /usr/bin/python3 scripts/close_range_update_study.py 300 13.2 22 26.4 44
  echo
  echo "The ray update's reach in the tracker: base holds the receiver within 3 std of a component"
  echo "(tracker.ray_update.receiver_within_std=3), new within R; one build, same seeds,"
  echo "by scripts/measure_ray_update_reach.sh (scripts/compare_builds.py's tables: base → new)."
  for reach in $reaches; do
    echo
    echo "## R = $reach"
    /usr/bin/python3 scripts/compare_builds.py "$binary" "$binary" --out "$out/within_$reach" "${case_args[@]}" \
      --base-set tracker.ray_update.receiver_within_std=3 --new-set "tracker.ray_update.receiver_within_std=$reach"
  done
} > docs/data/ray_update_reach.md.partial
mv docs/data/ray_update_reach.md.partial docs/data/ray_update_reach.md
echo "wrote docs/data/ray_update_reach.md"
