#!/usr/bin/env bash
# Two builds' Google Benchmarks, run alternately on one machine, so that the
# figures docs/performance.md compares come from the same conditions: for
# each round, the base binary then the new one, medians of 5 repetitions.
#   ./scripts/compare_benchmarks.sh BASE_BENCH NEW_BENCH [FILTER] [ROUNDS]
# e.g. build the commit before a change in a git worktree, then
#   ./scripts/compare_benchmarks.sh ../base/build/default/bin/infosched_bench \
#       build/default/bin/infosched_bench BM_ClosedFormComponentEvaluations 2
# Each binary loads the plugins of its own build tree. Run it on an
# otherwise idle machine.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 BASE_BENCH NEW_BENCH [FILTER] [ROUNDS]" >&2
  exit 2
fi
base=$1 new=$2 filter=${3:-BM_ClosedFormComponentEvaluations} rounds=${4:-2}
for bench in "$base" "$new"; do
  [ -x "$bench" ] || { echo "$bench: not an executable benchmark binary" >&2; exit 2; }
done
for round in $(seq 1 "$rounds"); do
  for which in base new; do
    bench=$base
    [ "$which" = new ] && bench=$new
    "$bench" --benchmark_filter="$filter" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>/dev/null |
      awk -v w="$which" -v r="$round" '/_median/ {print "round " r, w, $1, $2, $3, $NF}'
  done
done
