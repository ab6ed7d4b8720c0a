#!/usr/bin/python3
"""The first metric time after FROM_S at which a reported track is within
DIST_M of a target: how long a target went untracked. docs/results.md's
start times of T2 in heavy_clutter's realisation 326 (and 1267) come from
replaying its logged measurements (LOG, as in association_summary.py) with

    infosched track CONFIG --measurements LOG --out REPLAY
    first_tracked.py OUT REPLAY 326 T2 100 25

where OUT holds the simulate run's truth.csv (the simulate run of
association_summary.py, with `tentative_update: branch`) and CONFIG is
configs/stress/heavy_clutter.yaml (35 s: tentative tracks shared), or that
file with `tentative_update: branch` added under `tracker:` (88 s), and with
one line changed besides: `max_hypotheses: 2000` (58 s), or `rate_hz: 0.02`
/ `0.05` under `birth:` (37 s / 35 s).

    first_tracked.py TRUTH_DIR TRACKS_DIR REALISATION TARGET [DIST_M [FROM_S]]
"""
import collections
import csv
import math
import sys

import numpy as np

from trace_realisation import STATE, interpolated, rows


def main(truth_dir, tracks_dir, realisation, target, dist_m=100.0, from_s=0.0):
    knots = {float(r["time_s"]): np.array([float(r[k]) for k in STATE])
             for r in rows(f"{truth_dir}/truth.csv", realisation) if r["target"] == target}
    by_time = collections.defaultdict(list)
    for r in rows(f"{tracks_dir}/tracks.csv", realisation):
        by_time[float(r["time_s"])].append(r)
    for t in sorted(by_time):
        s = interpolated(knots, t)
        if t < float(from_s) or s is None:
            continue
        for r in by_time[t]:
            if math.hypot(float(r["x_m"]) - s[0], float(r["y_m"]) - s[2]) < float(dist_m):
                print(f"{target} first tracked within {float(dist_m):g} m at {t:g} s (track {r['track']})")
                return
    print(f"{target} never tracked within {float(dist_m):g} m after {float(from_s):g} s")


if __name__ == "__main__":
    main(*sys.argv[1:])
