#!/usr/bin/env python3
"""Writes the EKF/UKF toolbox's bearings-only demo data as an infosched
measurement log (measurements.csv) and its truth (truth.csv), for `N` runs.

The demo (section 3.3 of the toolbox's documentation): the target starts at
the origin moving along x at unit speed and makes three left-hand quarter
turns, during steps 50-100, 200-250 and 350-400, at the rate pi/2/(51 dt)
plus N(0, 0.01^2) per step; each step of dt = 0.01 it moves by the exact
solution of that turn (the toolbox's expm(F dt)), then each sensor measures
its bearing with N(0, 0.05^2) noise.
"""
import argparse
import csv
import math
import os

import numpy as np

SENSORS = {"S1": (-1.0, -2.0), "S2": (1.0, 1.0)}
SIGMA_RAD = 0.05
DT = 0.01
STEPS = 500
TURNS = ((50, 100), (200, 250), (350, 400))  # the toolbox's 1-based steps


def turn_rates(rng):
    a = np.zeros(STEPS)
    for first, last in TURNS:
        a[first - 1:last] = math.pi / 2 / 51 / DT + 0.01 * rng.standard_normal(last - first + 1)
    return a


def step(state, rate):
    """expm(F dt) state for F = [[0,0,1,0],[0,0,0,1],[0,0,0,rate],[0,0,-rate,0]]
    in the toolbox's order (x, y, vx, vy)."""
    x, y, vx, vy = state
    wt = rate * DT
    if abs(wt) < 1e-12:
        return (x + vx * DT, y + vy * DT, vx, vy)
    s, c = math.sin(wt), math.cos(wt)
    return (x + (vx * s + vy * (1 - c)) / rate,
            y + (-vx * (1 - c) + vy * s) / rate,
            vx * c + vy * s,
            -vx * s + vy * c)


def wrapped(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", required=True, help="folder for measurements.csv and truth.csv")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    os.makedirs(args.out, exist_ok=True)
    with open(f"{args.out}/measurements.csv", "w", newline="") as mf, \
         open(f"{args.out}/truth.csv", "w", newline="") as tf:
        measurements, truth = csv.writer(mf), csv.writer(tf)
        measurements.writerow(["realisation", "time_s", "receiver", "sensor", "setting", "value_0", "value_1",
                               "origin", "true_value_0", "true_value_1", "receiver_x_m", "receiver_y_m"])
        truth.writerow(["realisation", "time_s", "x_m", "vx_mps", "y_m", "vy_mps"])
        for run in range(args.runs):
            state = (0.0, 0.0, 1.0, 0.0)
            rates = turn_rates(rng)
            truth.writerow([run, 0.0, 0.0, 1.0, 0.0, 0.0])
            for k in range(STEPS):
                state = step(state, rates[k])
                t = (k + 1) * DT  # the same double as the metric times k * time_step_s
                truth.writerow([run, repr(t), repr(state[0]), repr(state[2]), repr(state[1]), repr(state[3])])
                for name, (sx, sy) in SENSORS.items():
                    exact = math.atan2(state[1] - sy, state[0] - sx)
                    value = wrapped(exact + SIGMA_RAD * rng.standard_normal())
                    measurements.writerow([run, repr(t), name, "aoa", "", repr(value), "", "T1", repr(exact), "",
                                           sx, sy])


if __name__ == "__main__":
    main()
