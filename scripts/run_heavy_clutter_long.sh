#!/usr/bin/env bash
# The heavy-clutter case at 1600 realisations, the scheduled policies only
# (Renyi and KL): the suite's 400 leave RMS/PCRLB's 95% interval too wide to
# decide "<= 1.3" (its tail is a few realisations in which a false alarm
# near a target is taken for it), and NEES is as heavy-tailed. Writes
# docs/data/<config>_long.md: the stress table of that run, and the
# per-realisation NEES spread (median, the largest, the mean without them).
# About 35 minutes on 2 idle cores.
#   CONFIG=path   (default configs/stress/heavy_clutter.yaml; also
#                 configs/stress/heavy_clutter_stand_off.yaml)
#   RUNS=N   realisations (default 1600)
#   BIN=path/to/infosched   (default: build it and use the build tree's)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
config=${CONFIG:-configs/stress/heavy_clutter.yaml}
name=$(basename "$config" .yaml)
out=${OUT:-results/${name}_long}
runs=${RUNS:-1600}
"$bin" run "$config" --runs "$runs" --policy renyi --policy kl --out "$out" --no-plot > /dev/null
mkdir -p docs/data
{
  echo "# $name at $runs realisations (scripts/run_heavy_clutter_long.sh)"
  echo
  /usr/bin/python3 scripts/stress_table.py "$out"
  echo
  /usr/bin/python3 scripts/nees_spread.py "$out/runs.csv"
} > "docs/data/${name}_long.md"
echo "tables in docs/data/${name}_long.md"
