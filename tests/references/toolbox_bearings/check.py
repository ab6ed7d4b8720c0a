#!/usr/bin/env python3
"""The toolbox reference as a test: generates `--runs` runs of the demo's
data, replays them with `infosched track` and scores them (score.py).
Exits 1, saying which figure, if the RMSE exceeds `--rmse-at-most`, if any
reported covariance is not positive definite, or if the NEES is not a
finite non-negative number."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import score  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--infosched", required=True, help="the infosched program")
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rmse-at-most", type=float, required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([sys.executable, os.path.join(HERE, "generate.py"), "--runs", str(args.runs), "--seed",
                        str(args.seed), "--out", out], check=True)
        subprocess.run([args.infosched, "track", os.path.join(HERE, "config.yaml"), "--measurements",
                        os.path.join(out, "measurements.csv"), "--out", os.path.join(out, "replay")], check=True,
                       stdout=subprocess.DEVNULL)
        result = score.score(score.read_truth(os.path.join(out, "truth.csv")), os.path.join(out, "replay", "tracks.csv"))
    print(json.dumps(result, indent=2))
    problems = []
    if result["rmse_mean"] > args.rmse_at_most:
        problems.append(f"RMSE {result['rmse_mean']:.4f} above {args.rmse_at_most}")
    if result["covariances_not_positive_definite"]:
        problems.append(f"{result['covariances_not_positive_definite']} reported covariances not positive definite")
    nees = result["nees_mean"]
    if nees is None or not math.isfinite(nees) or nees < 0.0:
        problems.append(f"NEES {nees} is not a finite non-negative number")
    for p in problems:
        print("toolbox_bearings:", p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
