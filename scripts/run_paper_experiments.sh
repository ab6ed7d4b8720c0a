#!/usr/bin/env bash
# The main job: set up, build, and run both paper experiments
# (configs/paper/*.yaml, 200 realisations each) with results and plots under
# results/studies/paper/ (the `paper` study of scripts/studies.yaml, which
# also writes the tables docs/results.md quotes to docs/data/paper_results.md
# and its plots to docs/img). Each run prints its table as it ends.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default > /dev/null
cmake --build --preset default
/usr/bin/python3 scripts/study.py run paper --bin build/default/bin

echo
echo "== summary (time averages from t = 10 s)"
/usr/bin/python3 - <<'PY'
import json
for name in ("type_orientation", "trajectory"):
    folder = f"results/studies/paper/{name}"
    with open(f"{folder}/summary.json") as f:
        s = json.load(f)
    print(f"\n{name}: {s['runs']} realisations, {s['wall_s']:.1f} s; plots in {folder}/*.png")
    print(f"  {'policy':<14} {'RMS (m)':>8} {'final (m)':>9} {'RMS/CRB':>8} {'decision us':>12}")
    for p in s["policies"]:
        print(f"  {p['name']:<14} {p['rms_position_m']:8.1f} {p['rms_position_final_m']:9.1f} "
              f"{p['rms_over_pcrlb_paired']:8.2f} {p['decision_time_us']['median']:12.1f}")
PY
