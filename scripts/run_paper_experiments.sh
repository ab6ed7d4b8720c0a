#!/usr/bin/env bash
# The main job: set up, build, and run both paper experiments
# (configs/paper/*.yaml, 200 realisations each) with results and plots under
# results/. Each run prints its table at the end; the tables docs/results.md
# quotes are written to docs/data/paper_results.md.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default > /dev/null
cmake --build --preset default
for config in type_orientation trajectory; do
  echo
  echo "== configs/paper/${config}.yaml"
  build/default/bin/infosched run "configs/paper/${config}.yaml" --out "results/${config}"
done

echo
echo "== summary (time averages from t = 10 s)"
/usr/bin/python3 - <<'PY'
import json
for name in ("type_orientation", "trajectory"):
    with open(f"results/{name}/summary.json") as f:
        s = json.load(f)
    print(f"\n{name}: {s['runs']} realisations, {s['wall_s']:.1f} s; plots in results/{name}/*.png")
    print(f"  {'policy':<14} {'RMS (m)':>8} {'final (m)':>9} {'RMS/CRB':>8} {'decision us':>12}")
    for p in s["policies"]:
        print(f"  {p['name']:<14} {p['rms_position_m']:8.1f} {p['rms_position_final_m']:9.1f} "
              f"{p['rms_over_pcrlb_paired']:8.2f} {p['decision_time_us']['median']:12.1f}")
PY
mkdir -p docs/data
/usr/bin/python3 scripts/paper_tables.py results/type_orientation results/trajectory > docs/data/paper_results.md
echo "tables in docs/data/paper_results.md"
# The plots docs/results.md shows.
mkdir -p docs/img
cp results/type_orientation/rms.png docs/img/a_rms.png
for p in S1 S2; do cp "results/type_orientation/actions_$p.png" "docs/img/a_actions_$p.png"; done
cp results/trajectory/rms.png docs/img/b_rms.png
for p in random scheduled; do cp "results/trajectory/paths_$p.png" "docs/img/b_paths_$p.png"; done
echo "plots in docs/img (a_*, b_*)"
