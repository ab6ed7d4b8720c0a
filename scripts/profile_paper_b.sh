#!/usr/bin/env bash
# Where the time goes in paper B (scheduled policy, 2 realisations, 1 thread):
# callgrind instruction counts (repeatable), inclusive shares of the parts
# docs/performance.md names, written to docs/data/callgrind_b_scheduled.md.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" build/default/bin/infosched run \
  configs/paper/trajectory.yaml --runs 2 --threads 1 --policy scheduled --no-plot --out "$work/run" > /dev/null 2>&1
callgrind_annotate --inclusive=yes "$work/cg.out" > "$work/annotated.txt" 2> /dev/null
/usr/bin/python3 - "$work/annotated.txt" > docs/data/callgrind_b_scheduled.md.partial <<'PY'
import re, sys
parts = [("tracker updates (MhtTracker::update)", "infosched::MhtTracker::update("),
         ("  of which UKF updates", "ukf_update.cpp:infosched::ukf_update("),
         ("  of which the nonlinearity test and splitting", "infosched::split_for_update("),
         ("  of which mixture reduction", "gaussian_mixture.cpp:infosched::GaussianMixture::reduce("),
         ("scheduling decisions (Run::decide)", "Run::decide("),
         ("  of which the closed-form reward", "closed_form_reward.cpp:infosched::ClosedFormReward::evaluate("),
         ("seeding keyed generators (make_keyed_generator)", "random.cpp:infosched::make_keyed_generator("),
         ("Cramér–Rao bound (position_bound_mse)", "position_bound.cpp:infosched::position_bound_mse(")]
lines = open(sys.argv[1]).read().splitlines()
print("`valgrind --tool=callgrind infosched run configs/paper/trajectory.yaml --runs 2 --threads 1 --policy scheduled`")
print("(scripts/profile_paper_b.sh); inclusive shares of all instructions.\n")
print("| part | share |\n|---|---|")
for label, key in parts:
    share = next((m.group(1) for l in lines if key in l and not l.lstrip().startswith("=>")
                  for m in [re.match(r"\s*[\d,]+ \(\s*([\d.]+)%\)", l)] if m), None)
    print(f"| {label} | {share + '%' if share else '–'} |")
PY
mv docs/data/callgrind_b_scheduled.md.partial docs/data/callgrind_b_scheduled.md
cat docs/data/callgrind_b_scheduled.md
