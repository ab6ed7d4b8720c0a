#!/usr/bin/env bash
# What component splitting costs and buys in paper B: the coordinate
# (scheduled) and NLopt policies on 2 threads, 200 realisations (RUNS=N to
# change), with the default tracker (pieces by each component's share of
# its track), with every component allowed max_pieces
# (tracker.split.pieces_by_weight: false) and with splitting off
# (tracker.split.nonlinearity_threshold: 0), each by `run --set`.
# Writes docs/data/split_cost.md from the runs' summary.json. Run it on an
# otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
out=${OUT:-results/split_cost}
runs=${RUNS:-200}
mkdir -p "$out" docs/data
for policy in scheduled nlopt; do
  for variant in by_weight every_piece without; do
    case $variant in
      by_weight) change=() ;;
      every_piece) change=(--set tracker.split.pieces_by_weight=false) ;;
      without) change=(--set tracker.split.nonlinearity_threshold=0) ;;
    esac
    build/default/bin/infosched run configs/paper/trajectory.yaml "${change[@]}" --runs "$runs" --policy "$policy" \
      --no-plot --out "$out/${variant}_$policy" > /dev/null 2>&1
  done
done
/usr/bin/python3 - "$out" "$runs" > docs/data/split_cost.md.partial <<'PY'
import json, sys
out, runs = sys.argv[1], sys.argv[2]
print(f"Paper B, {runs} realisations, 2 threads, by scripts/measure_split_cost.sh (wall_s and figures from summary.json): "
      "wall / RMS (m) / RMS over PCRLB (paired) / right at the end.\n")
print("| policy | pieces by weight (default) | every component up to max_pieces | no splitting |")
print("|---|---|---|---|")
for policy in ("scheduled", "nlopt"):
    cells = []
    for variant in ("by_weight", "every_piece", "without"):
        s = json.load(open(f"{out}/{variant}_{policy}/summary.json"))
        p = s["policies"][0]
        cells.append(f"{s['wall_s']:.1f} s / {p['rms_position_m']:.2f} / {p['rms_over_pcrlb_paired']:.3f} / "
                     f"{100 * p['final_cardinality_correct']:.1f}%")
    print(f"| {policy} | " + " | ".join(cells) + " |")
PY
mv docs/data/split_cost.md.partial docs/data/split_cost.md
cat docs/data/split_cost.md
