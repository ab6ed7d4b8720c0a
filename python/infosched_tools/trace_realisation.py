"""One realisation of `infosched simulate --tracks` output, second by second:
the true targets, each reported track (position, position std, the target
nearest to it, its distance and NEES against that target) and the platform
nearest to the track.

    infosched simulate CONFIG --policy P --runs K --tracks --no-plot --out OUT
    python3 -m infosched_tools.trace_realisation OUT K-1 [FROM_S TO_S]
"""
import collections
import csv
import math
import sys

import numpy as np

STATE = ("x_m", "vx_mps", "y_m", "vy_mps")


def rows(path, realisation):
    return [r for r in csv.DictReader(open(path)) if r["realisation"] == realisation]


def interpolated(knots, t):
    times = sorted(knots)
    if t < times[0] or t > times[-1]:
        return None
    i = int(np.searchsorted(times, t))
    if times[i] == t:
        return knots[t]
    t0, t1 = times[i - 1], times[i]
    w = (t - t0) / (t1 - t0)
    return knots[t0] * (1 - w) + knots[t1] * w


def main(out, realisation, from_s=0.0, to_s=math.inf):
    truth = collections.defaultdict(dict)
    for r in rows(f"{out}/truth.csv", realisation):
        truth[r["target"]][float(r["time_s"])] = np.array([float(r[k]) for k in STATE])
    platforms = collections.defaultdict(dict)
    for r in rows(f"{out}/platforms.csv", realisation):
        platforms[r["platform"]][float(r["time_s"])] = np.array([float(r["x_m"]), float(r["y_m"])])
    by_time = collections.defaultdict(list)
    for r in rows(f"{out}/tracks.csv", realisation):
        by_time[float(r["time_s"])].append(r)
    for t in sorted(by_time):
        if not from_s <= t <= to_s:
            continue
        present = {n: s for n, s in ((n, interpolated(k, t)) for n, k in truth.items()) if s is not None}
        print(f"t {t:g}: truth " + ", ".join(f"{n} ({s[0]:.0f}, {s[2]:.0f})" for n, s in present.items()))
        for r in by_time[t]:
            x = np.array([float(r[k]) for k in STATE])
            p = np.array([float(r[f"P{i}{j}"]) for i in range(4) for j in range(4)]).reshape(4, 4)
            line = f"    track {r['track']} ({x[0]:.0f}, {x[2]:.0f}) std {math.sqrt(p[0, 0] + p[2, 2]):.0f} m"
            if present:
                name, s = min(present.items(), key=lambda kv: math.hypot(*(x - kv[1])[[0, 2]]))
                e = x - s
                line += f"; nearest {name} {math.hypot(e[0], e[2]):.0f} m away, NEES {e @ np.linalg.solve(p, e):.0f}"
            near = [(n, math.hypot(*(interpolated(k, t) - x[[0, 2]]))) for n, k in platforms.items()
                    if interpolated(k, t) is not None]
            if near:
                n, d = min(near, key=lambda nd: nd[1])
                line += f"; platform {n} {d:.0f} m away"
            print(line)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], *(float(a) for a in sys.argv[3:5]))
