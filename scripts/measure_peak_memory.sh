#!/usr/bin/env bash
# Peak memory of `infosched run` against the number of realisations: paper
# experiment A, all four policies, 500, 5000 and 50 000 realisations on 2
# threads; writes docs/data/peak_memory.md from each run's summary.json
# (peak_memory_mb: the process's own getrusage). 50 000 realisations take
# about 8 minutes and 4 GB of records on disk.
#   BIN=path/to/infosched   (default: build it and use the build tree's)
#   COUNTS="500 5000"       (default: 500 5000 50000)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BIN:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
  BIN=build/default/bin/infosched
fi
out=${OUT:-results/peak_memory}
counts=${COUNTS:-500 5000 50000}
mkdir -p docs/data
{
  echo "Peak memory of \`infosched run configs/paper/type_orientation.yaml --threads 2\` (4 policies),"
  echo "by scripts/measure_peak_memory.sh on $(nproc) cores."
  echo
  echo "| realisations | peak memory (MB) | wall (s) |"
  echo "|---|---|---|"
  for n in $counts; do
    rm -rf "$out/$n"
    "$BIN" run configs/paper/type_orientation.yaml --runs "$n" --threads 2 --no-plot --out "$out/$n" > /dev/null
    /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(f\"| {s['runs']} | {s['peak_memory_mb']:.1f} | {s['wall_s']:.0f} |\")" "$out/$n/summary.json"
    rm -rf "$out/$n/records"
  done
} > docs/data/peak_memory.md.partial
mv docs/data/peak_memory.md.partial docs/data/peak_memory.md
cat docs/data/peak_memory.md
