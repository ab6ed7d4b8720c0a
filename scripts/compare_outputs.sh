#!/usr/bin/env bash
# Whether two builds give the same results: each runs the same configs with
# the same seeds, and the CSV outputs are compared byte for byte (summary.json
# holds timings, so only its non-timing fields are compared).
#   ./scripts/compare_outputs.sh BASE_INFOSCHED NEW_INFOSCHED RUNS CONFIG...
# e.g. build the commit before a change in a git worktree, then
#   ./scripts/compare_outputs.sh ../base/build/default/bin/infosched \
#       build/default/bin/infosched 60 configs/paper/type_orientation.yaml
# Each binary loads the plugins of its own build tree. Exits 1 if any output
# differs.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 BASE_INFOSCHED NEW_INFOSCHED RUNS CONFIG..." >&2
  exit 2
fi
base=$1 new=$2 runs=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for config in "$@"; do
  name=$(basename "$config" .yaml)
  for which in base new; do
    bin=$base
    [ "$which" = new ] && bin=$new
    if ! "$bin" run "$config" --runs "$runs" --no-plot --out "$work/$which/$name" > "$work/$which.$name.log" 2>&1; then
      echo "$which build failed on $config:" >&2
      tail -5 "$work/$which.$name.log" >&2
      exit 2
    fi
  done
  for file in "$work/base/$name"/*.csv; do
    f=$(basename "$file")
    if cmp -s "$file" "$work/new/$name/$f"; then
      echo "$name/$f: identical"
    else
      echo "$name/$f: DIFFERS"
      status=1
    fi
  done
  if /usr/bin/python3 - "$work/base/$name/summary.json" "$work/new/$name/summary.json" <<'PY'; then
import json, sys
TIMING = ("time", "_us", "cpu", "seconds", "memory", "rss", "wall", "per_s", "host", "threads", "started", "version")
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not any(t in k for t in TIMING)}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
a, b = (strip(json.load(open(p))) for p in sys.argv[1:3])
sys.exit(0 if a == b else 1)
PY
    echo "$name/summary.json: identical but for timing fields"
  else
    echo "$name/summary.json: DIFFERS"
    status=1
  fi
done
exit $status
