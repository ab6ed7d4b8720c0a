#!/usr/bin/env bash
# The kernel and decision benchmarks docs/performance.md quotes: builds, runs
# infosched_bench with 5 repetitions (medians reported) and writes the table
# to docs/data/benchmarks.txt. Run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 > /dev/null
mkdir -p docs/data
{
  echo "# build/default/bin/infosched_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true"
  echo "# $(nproc) cores; medians are the figures to quote"
  build/default/bin/infosched_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>&1 |
    grep -v "_mean\|_stddev\|_cv"
} > docs/data/benchmarks.txt.partial
mv docs/data/benchmarks.txt.partial docs/data/benchmarks.txt
cat docs/data/benchmarks.txt
