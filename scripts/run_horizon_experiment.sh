#!/usr/bin/env bash
# The long-horizon planner's documented runs, written to
# docs/data/horizon_results.md with the plots under results/horizon/:
# - configs/horizon/single_observer.yaml: one bearings-only observer, the
#   planner with h = 1, 3, 5, 8 (paired against h = 1), 200 realisations;
# - configs/horizon/paper_b_planner.yaml: paper experiment B, the planner with
#   h = 3 and 5 against the coordinate grid, stand-off on, 200 realisations;
# - the decision benchmarks on paper B's belief at 30 s.
#   RUNS=N   realisations per config (default: each config's own)
#   BIN=path/to/infosched   (default: build it and use the build tree's)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
bench=$(dirname "$bin")/infosched_bench
out=${OUT:-results/horizon}
runs=()
[ -n "${RUNS:-}" ] && runs=(--runs "$RUNS")
dirs=()
for name in single_observer paper_b_planner; do
  "$bin" run "configs/horizon/$name.yaml" "${runs[@]}" --out "$out/$name" > /dev/null
  dirs+=("$out/$name")
done
mkdir -p docs/data
{
  echo "# Long-horizon planner: documented runs"
  echo
  echo "Written by \`scripts/run_horizon_experiment.sh\`; plots (rms.png, paths_*.png) under $out/."
  echo
  /usr/bin/python3 scripts/paper_tables.py "${dirs[@]}"
  echo "Stand-off (paper B, 300 m): closest approach of C1 and C2 to a true target over every realisation and metric time:"
  echo
  for policy in scheduled horizon3 horizon5; do
    echo "- $(/usr/bin/python3 tests/integration/check_stand_off.py "$out/paper_b_planner" "$policy" 0 C1 C2 | sed "s/ (at least.*//")"
  done
  echo
  echo "Decision benchmarks on paper B's belief at 30 s (the coordinate policy's run; two controlled platforms and the"
  echo "scripted one; the planner starts from the grid's best action and its previous plan), 5 repetitions, medians:"
  echo
  echo '```'
  "$bench" --benchmark_filter='planner_belief' --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>&1 |
    grep "_median"
  echo '```'
} > docs/data/horizon_results.md.partial
mv docs/data/horizon_results.md.partial docs/data/horizon_results.md
mkdir -p docs/img
cp "$out/single_observer/rms.png" docs/img/horizon_single_observer_rms.png
for h in h1 h8; do cp "$out/single_observer/paths_$h.png" "docs/img/horizon_single_observer_paths_$h.png"; done
echo "tables in docs/data/horizon_results.md"
