#!/usr/bin/env python3
"""Scores `infosched track`'s tracks.csv against generate.py's truth.csv as
the toolbox does: per run, the RMSE of the position over the 500 steps
(t > 0); then the mean over runs. Also the mean NEES of the whole state and
of the position, and how many reported covariances are not positive definite
(each one a defect: a covariance the tracker reports must be one)."""
import argparse
import csv
import json
import math
from collections import defaultdict

import numpy as np


def read_truth(path):
    truth = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            truth[(int(row["realisation"]), float(row["time_s"]))] = np.array(
                [float(row[k]) for k in ("x_m", "vx_mps", "y_m", "vy_mps")])
    return truth


def score(truth, tracks_path):
    squared = defaultdict(list)
    nees, nees_position, not_pd = [], [], 0
    with open(tracks_path, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["time_s"])
            if t <= 0.0:
                continue
            run = int(row["realisation"])
            x = truth[(run, t)]
            m = np.array([float(row[k]) for k in ("x_m", "vx_mps", "y_m", "vy_mps")])
            p = np.array([float(row[f"P{i}{j}"]) for i in range(4) for j in range(4)]).reshape(4, 4)
            e = m - x
            squared[run].append(e[0] ** 2 + e[2] ** 2)
            if not np.all(np.isfinite(p)) or np.min(np.linalg.eigvalsh(0.5 * (p + p.T))) <= 0.0:
                not_pd += 1
                continue
            nees.append(float(e @ np.linalg.solve(p, e)))
            ep = e[[0, 2]]
            nees_position.append(float(ep @ np.linalg.solve(p[np.ix_([0, 2], [0, 2])], ep)))
    rmse = [math.sqrt(sum(v) / len(v)) for v in squared.values()]
    return {
        "runs": len(rmse),
        "estimates": sum(len(v) for v in squared.values()),
        "rmse_mean": float(np.mean(rmse)),
        "rmse_median": float(np.median(rmse)),
        "rmse_max": float(np.max(rmse)),
        "nees_mean": float(np.mean(nees)) if nees else None,
        "nees_position_mean": float(np.mean(nees_position)) if nees_position else None,
        "covariances_not_positive_definite": not_pd,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--truth", required=True)
    parser.add_argument("--tracks", required=True)
    args = parser.parse_args()
    print(json.dumps(score(read_truth(args.truth), args.tracks), indent=2))


if __name__ == "__main__":
    main()
