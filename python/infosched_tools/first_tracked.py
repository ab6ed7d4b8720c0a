"""The first metric time after FROM_S at which a reported track is within
DIST_M (default 100) of a target: how long a target went untracked. TRUTH_DIR
holds a simulate run's truth.csv, TRACKS_DIR the tracks.csv of that run or of
a replay of its measurements (`infosched track CONFIG --measurements LOG`),
so that tracker options can be compared on the same data.

    python3 -m infosched_tools.first_tracked TRUTH_DIR TRACKS_DIR REALISATION TARGET [DIST_M [FROM_S]]
"""
import collections
import math
import sys

import numpy as np

from .trace_realisation import STATE, interpolated, rows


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
