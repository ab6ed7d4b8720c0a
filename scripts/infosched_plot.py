#!/usr/bin/python3
"""Plots for infosched outputs (matplotlib from Debian, no other dependency).

    infosched_plot.py scenario DIR    # DIR/truth.csv, platforms.csv -> DIR/scenario.png
    infosched_plot.py run DIR         # DIR/timeseries.csv -> DIR/rms.png, ospa.png, cardinality.png
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def group_paths(rows, key, realisation="0"):
    paths = {}
    for r in rows:
        if r["realisation"] != realisation:
            continue
        xs, ys = paths.setdefault(r[key], ([], []))
        xs.append(float(r["x_m"]))
        ys.append(float(r["y_m"]))
    return paths


def plot_scenario(directory):
    truth = read_rows(os.path.join(directory, "truth.csv"))
    platforms = read_rows(os.path.join(directory, "platforms.csv"))
    fig, ax = plt.subplots(figsize=(7, 6))
    for name, (xs, ys) in group_paths(truth, "target").items():
        ax.plot(xs, ys, "-", color="tab:red", lw=1.5)
        ax.plot(xs[0], ys[0], "o", color="tab:red")
        ax.annotate(f"target {name}", (xs[0], ys[0]), textcoords="offset points", xytext=(5, 5))
    for name, (xs, ys) in group_paths(platforms, "platform").items():
        moving = max(xs) - min(xs) + max(ys) - min(ys) > 1.0
        ax.plot(xs, ys, "--" if moving else "", color="tab:blue", lw=1.2)
        ax.plot(xs[0], ys[0], "^", color="tab:blue", ms=9)
        ax.annotate(f"platform {name}", (xs[0], ys[0]), textcoords="offset points", xytext=(5, -12))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Scenario: targets (red, start o) and platforms (blue, start ^)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    out = os.path.join(directory, "scenario.png")
    fig.savefig(out + ".partial.png", dpi=110)
    os.replace(out + ".partial.png", out)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path + ".partial.png", dpi=110)
    os.replace(path + ".partial.png", path)
    plt.close(fig)


def column(rows, policy, key):
    xs, ys = [], []
    for r in rows:
        if r["policy"] == policy and r[key] != "":
            xs.append(float(r["time_s"]))
            ys.append(float(r[key]))
    return xs, ys


def plot_run(directory):
    rows = read_rows(os.path.join(directory, "timeseries.csv"))
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for i, p in enumerate(policies):
        c = colours[i % len(colours)]
        ax.plot(*column(rows, p, "rms_position_m"), "-", color=c, label=f"{p}: RMS error")
        ax.plot(*column(rows, p, "pcrlb_position_m"), ":", color=c, label=f"{p}: Cramér–Rao bound")
    ax.set_yscale("log")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("RMS position error (m)")
    ax.set_title("RMS position error and its Cramér–Rao bound")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, os.path.join(directory, "rms.png"))
    for key, label, name in (("ospa_m", "OSPA (m)", "ospa.png"),
                             ("cardinality_mean", "mean estimated number of targets", "cardinality.png")):
        fig, ax = plt.subplots(figsize=(8, 4))
        for i, p in enumerate(policies):
            ax.plot(*column(rows, p, key), "-", color=colours[i % len(colours)], label=p)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, os.path.join(directory, name))


def main(argv):
    commands = {"scenario": plot_scenario, "run": plot_run}
    if len(argv) != 3 or argv[1] not in commands:
        sys.stderr.write(__doc__)
        return 2
    commands[argv[1]](argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
