"""Where a tracker's covariance is too large or too small: NEES of the
reported tracks by the range from the track to its nearest receiver.

    python3 -m infosched_tools.nees_by_range [--by-truth] SIMULATE_OUT [FROM_S] [MATCH_M]

SIMULATE_OUT is the folder of `infosched simulate CONFIG --tracks --out ...`
(truth.csv, platforms.csv, tracks.csv). From FROM_S (default 20) on, each
reported track is paired with the nearest present target within MATCH_M
(default 100 m); per range band it prints how many pairs, the mean position
NEES (2 for a consistent tracker), velocity NEES (2), whole-state NEES (4),
the mean squared position error against the mean trace of the reported
position covariance, and the mean probability of the best hypothesis. Its
second table tells a covariance too small throughout from a tail: per band
the median position NEES (1.39 for chi-square with 2 degrees of freedom),
the share of pairs beyond chi-square's 99% point (9.21; 1% for a
consistent tracker), and the position NEES split along and across the ray
from the nearest receiver (each 1 when consistent).

The band is the range from the track's mean to the nearest receiver: what
the tracker knows. For a tracker whose covariance is right, NEES given
anything it knows averages the state's dimension; given the truth's range it
need not. With --by-truth the band is the range from the target instead,
which under control is biased: a platform flies to the estimate, so a target
10-25 m from it is one whose estimate is off by about that much (a band of
the errors' tail, over-confident by selection).
"""
import argparse
import collections
import csv
import os
import sys

import numpy as np

STATE = ("x_m", "vx_mps", "y_m", "vy_mps")
CHI2_2_99 = 9.21  # chi-square with 2 degrees of freedom: P(X > 9.21) = 0.01
BANDS = ((10, "< 10 m"), (25, "10-25 m"), (50, "25-50 m"), (500, "50-500 m"), (float("inf"), ">= 500 m"))


def main(folder, from_s, match_m, by_truth):
    truth = collections.defaultdict(list)
    for r in csv.DictReader(open(os.path.join(folder, "truth.csv"))):
        truth[(r["realisation"], float(r["time_s"]))].append(np.array([float(r[k]) for k in STATE]))
    receivers = collections.defaultdict(list)
    for r in csv.DictReader(open(os.path.join(folder, "platforms.csv"))):
        receivers[(r["realisation"], float(r["time_s"]))].append(np.array([float(r["x_m"]), float(r["y_m"])]))
    rows = collections.defaultdict(list)
    for r in csv.DictReader(open(os.path.join(folder, "tracks.csv"))):
        key = (r["realisation"], float(r["time_s"]))
        if key[1] < from_s or not truth[key] or not receivers[key]:
            continue
        mean = np.array([float(r[k]) for k in STATE])
        cov = np.array([[float(r[f"P{i}{j}"]) for j in range(4)] for i in range(4)])
        target = min(truth[key], key=lambda x: np.hypot(*(mean - x)[[0, 2]]))
        d = mean - target
        if np.hypot(d[0], d[2]) > match_m:
            continue
        where = target if by_truth else mean
        nearest = min(receivers[key], key=lambda p: np.hypot(p[0] - where[0], p[1] - where[2]))
        distance = np.hypot(nearest[0] - where[0], nearest[1] - where[2])
        band = next(name for limit, name in BANDS if distance < limit)

        def nees(idx):
            return d[idx] @ np.linalg.solve(cov[np.ix_(idx, idx)], d[idx])

        ray = np.array([mean[0] - nearest[0], mean[2] - nearest[1]])
        ray = ray / np.linalg.norm(ray) if np.linalg.norm(ray) > 0 else np.array([1.0, 0.0])
        position = cov[np.ix_([0, 2], [0, 2])]
        along, across = ray, np.array([-ray[1], ray[0]])
        e = d[[0, 2]]
        rows[band].append((nees([0, 2]), nees([1, 3]), nees([0, 1, 2, 3]), d[0] ** 2 + d[2] ** 2,
                           cov[0, 0] + cov[2, 2], float(r["hypothesis_probability"]),
                           (e @ along) ** 2 / (along @ position @ along),
                           (e @ across) ** 2 / (across @ position @ across)))
    print(f"| range from the {'target' if by_truth else 'track'} to the nearest receiver | pairs | position NEES | velocity NEES | NEES | "
          "squared position error (m²) | trace of position covariance (m²) | best hypothesis' probability |")
    print("|---|---|---|---|---|---|---|---|")
    for _, name in BANDS:
        if rows[name]:
            a = np.array(rows[name])
            m = a.mean(axis=0)
            print(f"| {name} | {len(a)} | {m[0]:.2f} | {m[1]:.2f} | {m[2]:.2f} | {m[3]:.1f} | {m[4]:.1f} | {m[5]:.2f} |")
    print()
    print("| band | median position NEES (1.39) | beyond chi-square's 99% point (1%) | "
          "position NEES along the ray (1) | across the ray (1) |")
    print("|---|---|---|---|---|")
    for _, name in BANDS:
        if rows[name]:
            a = np.array(rows[name])
            print(f"| {name} | {np.median(a[:, 0]):.2f} | {100 * np.mean(a[:, 0] > CHI2_2_99):.1f}% | "
                  f"{a[:, 6].mean():.2f} | {a[:, 7].mean():.2f} |")
    return 0


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--by-truth", action="store_true", help="band by the target's range (biased under control)")
    parser.add_argument("folder")
    parser.add_argument("from_s", nargs="?", type=float, default=20.0)
    parser.add_argument("match_m", nargs="?", type=float, default=100.0)
    args = parser.parse_args()
    sys.exit(main(args.folder, args.from_s, args.match_m, args.by_truth))
