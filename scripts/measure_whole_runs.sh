#!/usr/bin/env bash
# Whole-run cost on this machine: the issue-10 cost case (configs/stress/
# mixed.yaml: 3 targets, 4 platforms, 0.1 false alarms/s per receiver, 90 s,
# 4 policies) at 100 realisations, and both paper experiments at 200, all
# policies, 2 threads. Writes docs/data/whole_runs.md: wall time from each
# summary.json and every policy's decision median / p99. Run it on an
# otherwise idle machine.
#   BIN=path/to/infosched   (default: build it and use the build tree's)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
out=${OUT:-results/whole_runs}
run() {  # config runs name
  "$bin" run "$1" --runs "$2" --threads 2 --out "$out/$3" --no-plot > /dev/null
}
run configs/stress/mixed.yaml 100 mixed
run configs/paper/type_orientation.yaml 200 type_orientation
run configs/paper/trajectory.yaml 200 trajectory
mkdir -p docs/data
/usr/bin/python3 - "$out" > docs/data/whole_runs.md <<'PY'
import json, os, sys
out = sys.argv[1]
print("Whole runs on 2 threads (`./scripts/measure_whole_runs.sh`; wall time from summary.json)\n")
print("| config | realisations | policies | wall (s) |")
print("|---|---|---|---|")
rows = []
for name, config in (("mixed", "configs/stress/mixed.yaml"), ("type_orientation", "configs/paper/type_orientation.yaml"),
                     ("trajectory", "configs/paper/trajectory.yaml")):
    with open(os.path.join(out, name, "summary.json")) as f:
        s = json.load(f)
    print(f"| {config} | {s['runs']} | {len(s['policies'])} | {s['wall_s']:.1f} |")
    rows.append((config, s))
print("\nDecision latency per policy (µs, median / p99, from the run's log histogram):\n")
print("| config | policy | median | p99 |")
print("|---|---|---|---|")
for config, s in rows:
    for p in s["policies"]:
        d = p["decision_time_us"]
        print(f"| {config} | {p['name']} | {d['median']:.0f} | {d['p99']:.0f} |")
PY
echo "tables in docs/data/whole_runs.md"
