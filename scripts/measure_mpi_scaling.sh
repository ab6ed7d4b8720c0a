#!/usr/bin/env bash
# Wall time of paper experiment B (200 realisations, 4 policies) as one
# process and over MPI ranks on this machine, and the figures of the cost
# model in docs/performance.md ("Runs over MPI ranks"). Writes
# docs/data/mpi_scaling.md. Checks that every layout gives the same outputs.
# Run it on an otherwise idle machine.
#   BIN=path/to/infosched   (default: build it and use the build tree's)
#   RUNS=N                  (default 200)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
fi
bin=${BIN:-build/default/bin/infosched}
out=${OUT:-results/mpi_scaling}
runs=${RUNS:-200}
config=configs/paper/trajectory.yaml
mpi=(mpirun --allow-run-as-root --oversubscribe)
rm -rf "$out" && mkdir -p "$out"
timed() {  # name command...: wall seconds of the whole command, launcher included
  local name=$1; shift
  local start end
  start=$(date +%s.%N)
  "$@" > "$out/$name.log" 2>&1
  end=$(date +%s.%N)
  echo "$name $start $end" >> "$out/times.txt"
}
timed setup_k1 "$bin" run "$config" --runs 1 --threads 1 --out "$out/setup_k1" --no-plot
timed setup_k2 "${mpi[@]}" -n 2 "$bin" run "$config" --runs 2 --threads 1 --out "$out/setup_k2" --no-plot
timed k1_t1 "$bin" run "$config" --runs "$runs" --threads 1 --out "$out/k1_t1" --no-plot
timed k1_t2 "$bin" run "$config" --runs "$runs" --threads 2 --out "$out/k1_t2" --no-plot
timed k2_t1 "${mpi[@]}" -n 2 "$bin" run "$config" --runs "$runs" --threads 1 --out "$out/k2_t1" --no-plot
# Rank 0's serial part at the end: reading and aggregating every record.
timed aggregate "$bin" run "$config" --runs "$runs" --threads 2 --out "$out/k1_t2" --no-plot --resume
for layout in k1_t2 k2_t1; do
  for f in timeseries.csv runs.csv actions.csv paths.csv; do
    cmp -s "$out/k1_t1/$f" "$out/$layout/$f" || { echo "$layout: $f differs from the single-thread run" >&2; exit 1; }
  done
done
mkdir -p docs/data
/usr/bin/python3 - "$out" "$runs" > docs/data/mpi_scaling.md <<'PY'
import sys
out, runs = sys.argv[1], int(sys.argv[2])
t = {}
for line in open(f"{out}/times.txt"):
    name, start, end = line.split()
    t[name] = float(end) - float(start)
work = t["k1_t1"] - t["setup_k1"]  # CPU work of all realisations on one core
print(f"Paper experiment B (`configs/paper/trajectory.yaml`), {runs} realisations, 4 policies, on this 2-core "
      "machine (`./scripts/measure_mpi_scaling.sh`; wall time of the whole command, launcher included). "
      "Every layout wrote the same timeseries.csv, runs.csv, actions.csv and paths.csv.\n")
print("| layout | wall (s) | speed-up over 1 × 1 |")
print("|---|---|---|")
for key, label in (("k1_t1", "1 process × 1 thread"), ("k1_t2", "1 process × 2 threads"),
                   ("k2_t1", "mpirun -n 2 × 1 thread")):
    print(f"| {label} | {t[key]:.1f} | {t['k1_t1'] / t[key]:.2f} |")
print(f"\nFixed cost (one realisation): {t['setup_k1']:.2f} s as one process, {t['setup_k2']:.2f} s under "
      "mpirun -n 2 (launcher and MPI start-up included).")
print(f"Aggregating the {runs} records alone (a `--resume` with every record there): {t['aggregate']:.2f} s.")
print(f"Work: {work:.1f} core-seconds for {runs} realisations, {work / runs * 1000:.0f} ms each.")
PY
echo "tables in docs/data/mpi_scaling.md"
