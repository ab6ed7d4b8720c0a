#!/usr/bin/env bash
# Runs the stress suite (configs/stress) and the two paper experiments with
# the tracker in the loop and writes docs/data/stress_results.md: the scheduling
# gain of every scheduled policy against random, then per scenario and policy
# the belief's figures (number of targets right at the end,
# NEES, RMS against the bound, GOSPA and its paired difference to the first
# policy, uncovered share, breaks, switches, decision latency).
#   RUNS=N   realisations per scenario (default: each config's own)
#   BIN=path/to/infosched   (default: build it and use the build tree's)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
out=${OUT:-results/stress}
runs=()
[ -n "${RUNS:-}" ] && runs=(--runs "$RUNS")
dirs=()
for config in configs/stress/*.yaml configs/paper/*.yaml; do
  name=$(basename "$config" .yaml)
  "$bin" run "$config" "${runs[@]}" --out "$out/$name" --no-plot > /dev/null
  dirs+=("$out/$name")
done
mkdir -p docs/data
/usr/bin/python3 scripts/stress_table.py "${dirs[@]}" > docs/data/stress_results.md
echo "tables in docs/data/stress_results.md"
