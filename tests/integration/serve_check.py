#!/usr/bin/python3
"""`simulate --stream` and `infosched_tools.serve_check`: the second
realisation of a run streamed through `serve` over TCP takes every decision
the run took (sensor choices, settings and velocities, the random stream
keyed by realisation).

usage: serve_check.py INFOSCHED CONFIG POLICY OUTDIR"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
from infosched_tools import serve_check  # noqa: E402


def main():
    infosched, config, policy, out = sys.argv[1:5]
    done = subprocess.run([infosched, "simulate", config, "--policy", policy, "--runs", "2", "--stream", "--no-plot",
                           "--out", out], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"simulate: exit {done.returncode}\n{done.stdout}{done.stderr}")
    return serve_check.main([infosched, config, os.path.join(out, "streams", "r000001.jsonl"), "--policy", policy])


if __name__ == "__main__":
    sys.exit(main())
