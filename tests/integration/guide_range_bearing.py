#!/usr/bin/python3
"""The plugin guide's two-dimensional sensor in a run: every policy's track
is as good as its bound says (RMS / PCRLB near 1), its position NEES near
that of two dimensions (2), the final number of targets right, and no
covariance repaired or update refused.

usage: guide_range_bearing.py --infosched BIN --config YAML --out DIR
(INFOSCHED_PLUGIN_PATH must hold the guide's plugin)"""
import argparse
import json
import os
import subprocess
import sys


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--infosched", required=True)
    a.add_argument("--config", required=True)
    a.add_argument("--out", required=True)
    args = a.parse_args()
    subprocess.run([args.infosched, "run", args.config, "--no-plot", "--out", args.out], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(args.out, "summary.json")) as f:
        summary = json.load(f)
    problems = []
    # 12 realisations of 2 targets over 40 metric times: the ratio's Monte
    # Carlo error is a few per cent, the mean NEES's about 0.1.
    for p in summary["policies"]:
        name, ratio, nees = p["name"], p["rms_over_pcrlb_paired"], p["nees_mean"]
        if not 0.8 <= ratio <= 1.4:
            problems.append(f"{name}: RMS/PCRLB {ratio:.3f} outside [0.8, 1.4]")
        if not 1.4 <= nees <= 3.0:
            problems.append(f"{name}: position NEES {nees:.3f} outside [1.4, 3.0]")
        if p["final_cardinality_correct"] < 0.9:
            problems.append(f"{name}: final number right in {p['final_cardinality_correct']:.2f} of the runs")
        for count in ("covariance_repairs", "rejected_updates"):
            if p["tracker_counts"][count] != 0:
                problems.append(f"{name}: {count} {p['tracker_counts'][count]}")
        print(f"{name}: RMS/PCRLB {ratio:.3f}, NEES {nees:.3f}, final right {p['final_cardinality_correct']:.2f}")
    for problem in problems:
        print(problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
