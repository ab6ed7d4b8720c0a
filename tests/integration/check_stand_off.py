#!/usr/bin/python3
"""How close a policy's platforms came to the true targets (paths.csv, every
realisation and metric time): at least MIN_M for the policy with a stand-off,
and, with --closer-than, below it for one without (the stand-off must have had
something to prevent).

    check_stand_off.py RUN_DIR POLICY MIN_M PLATFORM [PLATFORM ...]
    check_stand_off.py RUN_DIR POLICY --closer-than M PLATFORM [PLATFORM ...]
"""
import csv
import math
import sys
from collections import defaultdict


def closest(run_dir, policy, platforms):
    targets = defaultdict(list)  # (realisation, time) -> positions
    mine = defaultdict(list)
    with open(f"{run_dir}/paths.csv") as f:
        for row in csv.DictReader(f):
            key = (row["realisation"], row["time_s"])
            xy = (float(row["x_m"]), float(row["y_m"]))
            if row["kind"] == "target":
                targets[key].append(xy)
            elif row["policy"] == policy and row["name"] in platforms:
                mine[key].append(xy)
    best = math.inf
    for key, positions in mine.items():
        for p in positions:
            for t in targets.get(key, []):
                best = min(best, math.dist(p, t))
    return best


def main(argv):
    run_dir, policy = argv[1], argv[2]
    if argv[3] == "--closer-than":
        limit, platforms = float(argv[4]), argv[5:]
        d = closest(run_dir, policy, platforms)
        print(f"{policy}: closest approach to a true target {d:.1f} m (expected below {limit} m)")
        return 0 if d < limit else 1
    limit, platforms = float(argv[3]), argv[4:]
    d = closest(run_dir, policy, platforms)
    print(f"{policy}: closest approach to a true target {d:.1f} m (at least {limit} m required)")
    return 0 if d >= limit else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
