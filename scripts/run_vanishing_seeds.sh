#!/usr/bin/env bash
# vanishing_under_platform (a platform free to fly onto a target that goes,
# 0.5 false alarms/s) at 400 realisations on three seeds: its RMS / PCRLB is
# carried by one realisation in a few hundred, so the suite's 100 do not
# show its tail. Writes docs/data/vanishing_seeds.md: the stress table of
# each seed, and per seed the scheduled policy's median and worst
# realisations, and against the same seed with tracker.scan_timing.take_back
# off (Renyi only; paired on each realisation's common random numbers). About
# two and a half minutes on 2 cores.
# Then Renyi alone at LONG realisations on a seed of its own, for the
# scenario's expected RMS / PCRLB with a tight interval.
#   SEEDS="5 6 8"   RUNS=400   LONG=2000   LONG_SEED=11
#   BIN=path/to/infosched (default: build it)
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
  "$bin" run "$config" --set tracker.scan_timing.take_back=false --policy renyi --runs "${RUNS:-400}" \
    --seed "$seed" --out "$out/seed_${seed}_no_take_back" --no-plot > /dev/null
  dirs+=("$out/seed_$seed")
done
"$bin" run "$config" --policy renyi --runs "${LONG:-2000}" --seed "${LONG_SEED:-11}" --out "$out/long" \
  --no-plot > /dev/null
mkdir -p docs/data
{
  echo "Written by scripts/run_vanishing_seeds.sh ($(git rev-parse --short HEAD))."
  echo
  /usr/bin/python3 scripts/stress_table.py "${dirs[@]}"
  echo
  /usr/bin/python3 - "$out/long" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
p = s["policies"][0]
low, high = p["rms_over_pcrlb_paired_ci95"]
print(f"renyi alone, {s['runs']} realisations, seed {s['seed']}: RMS / PCRLB (paired) {p['rms_over_pcrlb_paired']:.2f} "
      f"({low:.2f}–{high:.2f}), mean NEES {p['nees_mean']:.2f}, right at the end {p['final_cardinality_correct']:.3f}")
PY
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

def renyi(d):
    rows = {r["realisation"]: r for r in csv.DictReader(open(d + "/runs.csv")) if r["policy"] == "renyi"}
    summary = next(p for p in json.load(open(d + "/summary.json"))["policies"] if p["name"] == "renyi")
    return rows, summary
print()
print("take_back on against off, renyi: RMS / PCRLB (paired, 95%), and the per-realisation GOSPA difference on − off (m, 95%)")
print()
print("| seed | on | off | GOSPA on − off (m) | GOSPA's false tracks per time bin, on / off | its localisation (m), on / off |")
print("|---|---|---|---|---|---|")
for d in sys.argv[1:]:
    seed = json.load(open(d + "/summary.json"))["seed"]
    (on, s_on), (off, s_off) = renyi(d), renyi(d + "_no_take_back")
    diff = [float(on[k]["gospa_m"]) - float(off[k]["gospa_m"]) for k in on]
    half = 1.96 * statistics.stdev(diff) / len(diff) ** 0.5
    ratio = lambda s: f"{s['rms_over_pcrlb_paired']:.2f} ({s['rms_over_pcrlb_paired_ci95'][0]:.2f}–{s['rms_over_pcrlb_paired_ci95'][1]:.2f})"
    parts = lambda key, fmt: " / ".join(format(s["gospa_parts"][key], fmt) for s in (s_on, s_off))
    print(f"| {seed} | {ratio(s_on)} | {ratio(s_off)} | {statistics.mean(diff):+.2f} ± {half:.2f} | "
          f"{parts('false', '.3f')} | {parts('localisation_m', '.1f')} |")
PY
} > docs/data/vanishing_seeds.md
echo "tables in docs/data/vanishing_seeds.md"
