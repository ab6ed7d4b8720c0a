#!/usr/bin/env bash
# Where the separable Renyi kernel spends its time: perf record on
# BM_ClosedFormComponentEvaluations/renyi_separable, and the ten heaviest
# functions (self time). Needs perf (Debian: linux-perf). docs/performance.md
# quotes its shares.
#   BENCH=path/to/infosched_bench   (default: build it and use the build tree's)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${BENCH:-}" ]; then
  cmake --preset default > /dev/null && cmake --build --preset default -j2 --target infosched_bench > /dev/null
fi
bench=${BENCH:-build/default/bin/infosched_bench}
data=$(mktemp)
trap 'rm -f "$data"' EXIT
perf record -q -o "$data" "$bench" --benchmark_filter='BM_ClosedFormComponentEvaluations/renyi_separable' \
  --benchmark_min_time=2 > /dev/null 2>&1
perf report -i "$data" --no-children --stdio 2>/dev/null | grep -E '^ +[0-9.]+%' | head -10 | cut -c1-160
