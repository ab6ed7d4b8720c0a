#!/usr/bin/env bash
# vanishing_under_platform (a platform free to fly onto a target that goes,
# 0.5 false alarms/s) at 400 realisations on three seeds: its RMS / PCRLB is
# carried by one realisation in a few hundred, so the suite's 100 do not
# show its tail. Writes docs/data/vanishing_seeds.md: the stress table of
# each seed, and per seed the scheduled policy's median and worst
# realisations. About a minute on 2 cores.
#   SEEDS="5 6 8"   RUNS=400   BIN=path/to/infosched (default: build it)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
out=${OUT:-results/vanishing_seeds}
config=configs/stress/vanishing_under_platform.yaml
dirs=()
for seed in ${SEEDS:-5 6 8}; do
  "$bin" run "$config" --runs "${RUNS:-400}" --seed "$seed" --out "$out/seed_$seed" --no-plot > /dev/null
  dirs+=("$out/seed_$seed")
done
mkdir -p docs/data
{
  echo "Written by scripts/run_vanishing_seeds.sh ($(git rev-parse --short HEAD))."
  echo
  /usr/bin/python3 scripts/stress_table.py "${dirs[@]}"
  echo
  /usr/bin/python3 - "${dirs[@]}" <<'PY'
import csv, json, statistics, sys
print("| seed | policy | median realisation MSE (m²) | mean MSE without the two worst (m²) | worst realisation: MSE (m²), NEES |")
print("|---|---|---|---|---|")
for d in sys.argv[1:]:
    seed = json.load(open(d + "/summary.json"))["seed"]
    rows = [r for r in csv.DictReader(open(d + "/runs.csv")) if r["policy"] == "renyi"]
    mse = sorted(float(r["mean_squared_position_error_m2"]) for r in rows)
    worst = max(rows, key=lambda r: float(r["mean_squared_position_error_m2"]))
    print(f"| {seed} | renyi | {statistics.median(mse):.1f} | {sum(mse[:-2]) / (len(mse) - 2):.1f} | "
          f"{worst['realisation']}: {float(worst['mean_squared_position_error_m2']):.0f}, {float(worst['nees_mean']):.1f} |")
PY
} > docs/data/vanishing_seeds.md
echo "tables in docs/data/vanishing_seeds.md"
