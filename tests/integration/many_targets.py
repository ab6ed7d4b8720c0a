#!/usr/bin/python3
"""The short version of the many-target study (docs/data/many_targets.md):
16 emitters under eight static bearing receivers with 0.1 false alarms per
second each, a few realisations. With the suite's settings every run ends
with the number of targets right and the tracks' NEES near its expected 4;
with the default tracker (births at the fixed rate, young tracks confirmed at
once) neither holds, so the check sees the difference it exists for.

usage: many_targets.py INFOSCHED CONFIG OUTDIR"""
import json
import os
import subprocess
import sys

RUNS = "4"


def figures(infosched, config, out, *settings):
    args = [infosched, "run", config, "--runs", RUNS, "--no-plot", "--out", out]
    for s in settings:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {done.returncode}\n{done.stdout}{done.stderr}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["policies"][0]


def main():
    infosched, config, out = sys.argv[1:4]
    suite = figures(infosched, config, os.path.join(out, "suite"))
    before = figures(infosched, config, os.path.join(out, "before"), "tracker.undetected.births=false",
                     "tracker.tentative_until_beam=false")
    print(f"suite: right {suite['final_cardinality_correct']:.2f}, NEES {suite['nees_mean']:.2f}; "
          f"default tracker: right {before['final_cardinality_correct']:.2f}, NEES {before['nees_mean']:.2f}")
    # A mean NEES over 4 runs of 16 four-dimensional tracks sits within a few
    # tenths of 4 when the tracks are consistent; 8 leaves room for a slow
    # start and still fails the tens to hundreds a ghost gives.
    failures = []
    if suite["final_cardinality_correct"] < 1.0:
        failures.append("the suite's settings end a run with the number of targets wrong")
    if not suite["nees_mean"] < 8.0:
        failures.append(f"the suite's settings give NEES {suite['nees_mean']:.2f}")
    if before["final_cardinality_correct"] >= 1.0 and before["nees_mean"] < 8.0:
        failures.append("the default tracker passes too: the case no longer tells them apart")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
