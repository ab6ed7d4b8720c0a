#!/usr/bin/env bash
# The Python module's cost per joint configuration (bench/python_rewards.py)
# into docs/data/python_rewards.txt, which docs/performance.md quotes.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default > /dev/null && cmake --build --preset default -j2 --target infosched_python > /dev/null
mkdir -p docs/data
PYTHONPATH=build/default/python /usr/bin/python3 bench/python_rewards.py | tee docs/data/python_rewards.txt
