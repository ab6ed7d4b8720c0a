#!/usr/bin/python3
"""Per policy, how a run's mean NEES spreads over its realisations
(runs.csv's nees_mean): the mean, the median, the five largest with their
realisation, and the mean without them, as a markdown table. The mean NEES
of summary.json weighs time bins rather than realisations, so its figure
differs a little from the mean here.

    nees_spread.py RUNS_CSV
"""
import csv
import math
import statistics
import sys


def main(path):
    by_policy = {}
    for row in csv.DictReader(open(path)):
        value = float(row["nees_mean"]) if row["nees_mean"] else math.nan
        if math.isfinite(value):
            by_policy.setdefault(row["policy"], []).append((value, int(row["realisation"])))
    print("| policy | realisations | mean NEES | median | five largest (realisation: NEES) | mean without them |")
    print("|---|---|---|---|---|---|")
    for policy, pairs in by_policy.items():
        values = [v for v, _ in pairs]
        largest = sorted(pairs, reverse=True)[:5]
        rest = sorted(values)[:-5] if len(values) > 5 else values
        shown = ", ".join(f"{r}: {v:.0f}" for v, r in largest)
        print(f"| {policy} | {len(values)} | {statistics.fmean(values):.2f} | {statistics.median(values):.2f} | "
              f"{shown} | {statistics.fmean(rest):.2f} |")


if __name__ == "__main__":
    main(sys.argv[1])
