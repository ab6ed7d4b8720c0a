#!/usr/bin/env bash
# What component splitting costs in paper B: 40 realisations of the
# coordinate and NLopt policies on 2 threads, with the default tracker and
# with splitting off (tracker.split.nonlinearity_threshold: 0, in a copy of
# the config). Writes docs/data/split_cost.md from the runs' summary.json.
# Run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
out=${OUT:-results/split_cost}
mkdir -p "$out" docs/data
# The same directory as the original, so its relative paths still resolve.
no_split=configs/paper/.trajectory_no_split.yaml
trap 'rm -f "$no_split"' EXIT
sed 's/^tracker:$/tracker:\n  split: {nonlinearity_threshold: 0}/' configs/paper/trajectory.yaml > "$no_split"
for policy in scheduled nlopt; do
  build/default/bin/infosched run configs/paper/trajectory.yaml --runs 40 --policy "$policy" --no-plot \
    --out "$out/with_$policy" > /dev/null 2>&1
  build/default/bin/infosched run "$no_split" --runs 40 --policy "$policy" --no-plot \
    --out "$out/without_$policy" > /dev/null 2>&1
done
/usr/bin/python3 - "$out" > docs/data/split_cost.md.partial <<'PY'
import json, sys
out = sys.argv[1]
print("Paper B, 40 realisations, 2 threads, by scripts/measure_split_cost.sh (wall_s and figures from summary.json).\n")
print("| policy | without splitting: wall / RMS over PCRLB (paired) / right at end | with (default) |")
print("|---|---|---|")
for policy in ("scheduled", "nlopt"):
    cells = []
    for variant in ("without", "with"):
        s = json.load(open(f"{out}/{variant}_{policy}/summary.json"))
        p = s["policies"][0]
        cells.append(f"{s['wall_s']:.1f} s / {p['rms_over_pcrlb_paired']:.2f} / {100 * p['final_cardinality_correct']:.1f}%")
    print(f"| {policy} | {cells[0]} | {cells[1]} |")
PY
mv docs/data/split_cost.md.partial docs/data/split_cost.md
cat docs/data/split_cost.md
