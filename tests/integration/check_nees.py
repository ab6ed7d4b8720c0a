#!/usr/bin/python3
"""NEES consistency of a run, judged on the right spread: each realisation's
time-averaged NEES (runs.csv, `nees_mean`) is one sample; their mean must lie
within three standard errors of the state dimension, with the standard error
from the realisations' own spread (which carries the correlation between time
bins that a per-bin chi-square interval ignores).

    check_nees.py RUN_DIR POLICY DIMENSION [LOW_FACTOR]

LOW_FACTOR (default 1): accept a mean down to LOW_FACTOR x DIMENSION (a
conservative tracker over-states its covariance, which is safe); it is never
allowed to exceed DIMENSION by more than three standard errors.
"""
import csv
import math
import sys


def main(run_dir, policy, dimension, low_factor="1"):
    dimension, low_factor = float(dimension), float(low_factor)
    values = []
    with open(f"{run_dir}/runs.csv") as f:
        for row in csv.DictReader(f):
            if row["policy"] == policy and row["nees_mean"] != "":
                values.append(float(row["nees_mean"]))
    n = len(values)
    if n < 10:
        print(f"FAILED: only {n} realisations with a NEES for '{policy}'")
        return 1
    mean = sum(values) / n
    se = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1) / n)
    low, high = low_factor * dimension - 3 * se, dimension + 3 * se
    print(f"{policy}: mean NEES {mean:.3f} +- {se:.3f} (standard error, {n} realisations); "
          f"accepted [{low:.3f}, {high:.3f}]")
    if not low <= mean <= high:
        print("FAILED: the tracker's covariance is not consistent with its errors")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
