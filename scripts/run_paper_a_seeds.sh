#!/usr/bin/env bash
# Paper A's S2 over many seeds, on this tree and on a reference commit (by
# default cf0dd38, the tree issue 10 was filed on, whose main job gave S2
# 29.4 m): is the main job's single 200-realisation figure a property of the
# tracker or of its random draw? Runs S2 on seeds 1..SEEDS (200 realisations
# each, as the paper) and once on LONG realisations, for both trees; writes
# docs/data/paper_a_seeds.md. The reference is built in its own worktree under
# build/ (only the binary and the plugins paper A loads).
#   SEEDS=N  seeds (default 20)   LONG=N  realisations of the long run (default 4000)
#   REF=sha  the reference commit (default cf0dd38)
set -euo pipefail
cd "$(dirname "$0")/.."
SEEDS=${SEEDS:-20}
LONG=${LONG:-4000}
REF=${REF:-cf0dd38}
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null

ref_src="build/ref-$REF"
if [ ! -d "$ref_src" ]; then
  git worktree add --detach "$ref_src" "$REF" > /dev/null
fi
(cd "$ref_src" && cmake --preset default -DINFOSCHED_BUILD_BENCHMARKS=OFF > /dev/null &&
  cmake --build --preset default -j2 --target infosched infosched_reward_renyi infosched_search_fixed \
    infosched_search_grid infosched_search_random infosched_sensor_aoa infosched_sensor_tdoa > /dev/null)

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run_tree() {  # label, source dir
  local label=$1 src=$2
  for seed in $(seq 1 "$SEEDS"); do
    "$src/build/default/bin/infosched" run "$src/configs/paper/type_orientation.yaml" --policy S2 \
      --seed "$seed" --out "$out/$label/seed_$seed" --no-plot > /dev/null
  done
  "$src/build/default/bin/infosched" run "$src/configs/paper/type_orientation.yaml" --policy S2 \
    --runs "$LONG" --out "$out/$label/long" --no-plot > /dev/null
}
run_tree current .
run_tree reference "$ref_src"

/usr/bin/python3 - "$out" "$SEEDS" "$LONG" "$REF" "$(git rev-parse --short HEAD)" > docs/data/paper_a_seeds.md <<'EOF'
import json, statistics, sys
out, seeds, long_runs, ref, head = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
def s2(path):
    return json.load(open(f"{path}/summary.json"))["policies"][0]
print(f"Written by scripts/run_paper_a_seeds.sh ({head}; reference {ref}). Paper A, policy S2,")
print("RMS position error averaged over t >= 10 s (the main job's column). The two trees draw from")
print("different generators (the reference predates xoshiro256**), so a seed is not the same draw in both.\n")
print(f"| tree | seed 1 (200) | mean over seeds 1-{seeds} (200 each), 95% | sd | min - max | {long_runs} realisations: RMS | PCRLB | RMS / PCRLB | mean NEES |")
print("|---|---|---|---|---|---|---|---|---|")
for label, name in (("reference", f"{ref} (issue 10 filed)"), ("current", head)):
    v = [s2(f"{out}/{label}/seed_{k}")["rms_position_m"] for k in range(1, seeds + 1)]
    g = s2(f"{out}/{label}/long")
    print(f"| {name} | {v[0]:.2f} | {statistics.mean(v):.2f} ± {1.96 * statistics.stdev(v) / len(v) ** 0.5:.2f} | {statistics.stdev(v):.2f} | "
          f"{min(v):.2f} - {max(v):.2f} | {g['rms_position_m']:.2f} | {g['pcrlb_position_m']:.2f} | "
          f"{g['rms_over_pcrlb']:.3f} | {g['nees_mean']:.2f} |")
print("\nPer seed (m):\n")
for label in ("reference", "current"):
    v = [s2(f"{out}/{label}/seed_{k}")["rms_position_m"] for k in range(1, seeds + 1)]
    print(f"- {label}: " + ", ".join(f"{x:.2f}" for x in v))
EOF
echo "table in docs/data/paper_a_seeds.md"
