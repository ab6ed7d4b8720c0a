#!/usr/bin/python3
"""The same run with the tracker in the loop on 1 and on 3 threads gives the
same outputs, byte for byte (timing figures aside): every draw is keyed by
realisation and results are aggregated in realisation order.

    thread_invariance_test.py INFOSCHED CONFIG WORK_DIR RUNS [POLICY ...]
"""
import json
import os
import subprocess
import sys

TIMING = {"wall_s", "cpu_s", "decision_time_us", "peak_memory_mb", "threads"}


def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in TIMING}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o


def main(infosched, config, work, runs, *policies):
    outs = []
    for threads in (1, 3):
        out = os.path.join(work, f"threads_{threads}")
        cmd = [infosched, "run", config, "--runs", runs, "--threads", str(threads), "--no-plot", "--out", out]
        for p in policies:
            cmd += ["--policy", p]
        subprocess.run(cmd, check=True, capture_output=True)
        outs.append(out)
    failures = []
    for name in ("timeseries.csv", "runs.csv", "actions.csv", "paths.csv"):
        a, b = (open(os.path.join(o, name)).read() for o in outs)
        if a != b:
            failures.append(name)
    a, b = (strip(json.load(open(os.path.join(o, "summary.json")))) for o in outs)
    if a != b:
        failures.append("summary.json")
    if failures:
        print("FAILED: 1 and 3 threads differ in", ", ".join(failures))
        return 1
    print(f"{runs} realisations: identical outputs on 1 and 3 threads")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
