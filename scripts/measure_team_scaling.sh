#!/usr/bin/env bash
# Cost of one coordinate-search decision against the team size m = 2 ... 32
# (configs/scale/team_mNN.yaml: the same 8 targets and 8 x 2 velocity grid;
# the belief each team's own run has at 30 s), and the log-log slope of the
# median against m (the paper: linear in m, slope 1). Writes
# docs/data/team_scaling.md. Run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
build/default/bin/infosched_bench --benchmark_filter='BM_Decision/team_' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_format=json > results/team_scaling.json
mkdir -p docs/data
/usr/bin/python3 - results/team_scaling.json > docs/data/team_scaling.md <<'PY'
import json, math, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
rows = []
for b in runs:
    m = int(b["run_name"].split("team_m")[1][:2])
    rows.append((m, b["p50_us"], b["p99_us"], b["evaluations"], b["belief_components"]))
rows.sort()
xs = [math.log(r[0]) for r in rows]
ys = [math.log(r[1]) for r in rows]
n = len(xs)
slope = (n * sum(x * y for x, y in zip(xs, ys)) - sum(xs) * sum(ys)) / (n * sum(x * x for x in xs) - sum(xs) ** 2)
print("One coordinate-search decision against the team size (`./scripts/measure_team_scaling.sh`;")
print("Google Benchmark, median of 3 repetitions of each benchmark's per-decision median)\n")
print("| platforms m | decision median (µs) | p99 (µs) | reward evaluations | belief components |")
print("|---|---|---|---|---|")
for m, p50, p99, ev, comp in rows:
    print(f"| {m} | {p50:.0f} | {p99:.0f} | {ev:.0f} | {comp:.0f} |")
print(f"\nLog-log slope of the median against m: **{slope:.2f}** (linear in m: 1).")
PY
cat docs/data/team_scaling.md
