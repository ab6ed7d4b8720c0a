#!/usr/bin/python3
"""Plots for infosched outputs (matplotlib from Debian, no other dependency).

    infosched_plot.py scenario DIR    # DIR/truth.csv, platforms.csv -> DIR/scenario.png
    infosched_plot.py run DIR         # DIR/timeseries.csv -> DIR/rms.png, ospa.png, cardinality.png;
                                      # DIR/actions.csv -> DIR/actions_<policy>.png (choices that vary);
                                      # DIR/paths.csv -> DIR/paths_<policy>.png (policies that steer)
"""
import math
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


def target_mean_paths(paths):
    """Mean true position of each target per time over realisations."""
    sums = {}
    for r in paths:
        if r["kind"] != "target":
            continue
        key = (r["name"], float(r["time_s"]))
        x, y, n = sums.get(key, (0.0, 0.0, 0))
        sums[key] = (x + float(r["x_m"]), y + float(r["y_m"]), n + 1)
    out = {}
    for (name, t), (x, y, n) in sorted(sums.items(), key=lambda kv: kv[0][1]):
        out.setdefault(name, []).append((t, x / n, y / n))
    return out


def plot_actions(directory):
    rows = read_rows(os.path.join(directory, "actions.csv"))
    paths_file = os.path.join(directory, "paths.csv")
    targets = target_mean_paths(read_rows(paths_file)) if os.path.exists(paths_file) else {}
    for policy in dict.fromkeys(r["policy"] for r in rows):
        mine = [r for r in rows if r["policy"] == policy]
        platforms = list(dict.fromkeys(r["platform"] for r in mine))
        sensors = sorted({r["sensor"] for r in mine})
        settings = {r["setting"] for r in mine if r["setting"] != ""}
        if len(sensors) < 2 and len(settings) < 2:
            continue
        fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for j, name in enumerate(platforms):
            pr = [r for r in mine if r["platform"] == name]
            t = [float(r["time_s"]) for r in pr]
            axes[0].step(t, [sensors.index(r["sensor"]) + 0.05 * j for r in pr], where="post", label=name)
            st = [(float(r["time_s"]), float(r["setting"])) for r in pr if r["setting"] != ""]
            if st:
                axes[1].plot([a for a, _ in st], [b for _, b in st], ".", label=f"{name}: chosen")
            # Orientation perpendicular to the line of sight to the (first) target's mean path.
            if targets and st:
                first = next(iter(targets.values()))
                mx = {round(tt, 6): (x, y) for tt, x, y in first}
                px = {round(float(r["time_s"]), 6): (float(r["mean_x_m"]), float(r["mean_y_m"])) for r in pr}
                perp = []
                for tt in sorted(mx):
                    if tt in px:
                        dx, dy = mx[tt][0] - px[tt][0], mx[tt][1] - px[tt][1]
                        perp.append((tt, (math.degrees(math.atan2(dy, dx)) + 90.0) % 180.0))
                axes[1].plot([a for a, _ in perp], [b for _, b in perp], "--", lw=1, label=f"{name}: perpendicular to line of sight")
        axes[0].set_yticks(range(len(sensors)))
        axes[0].set_yticklabels(sensors)
        axes[0].set_ylabel("most selected sensor")
        axes[0].legend(fontsize=8)
        axes[0].set_title(f"{policy}: most selected actions over the realisations")
        axes[1].set_ylabel("most selected setting (deg)")
        axes[1].set_xlabel("time (s)")
        axes[1].grid(True, alpha=0.3)
        if settings:
            axes[1].legend(fontsize=7)
        save(fig, os.path.join(directory, f"actions_{policy}.png"))


def plot_paths(directory):
    rows = read_rows(os.path.join(directory, "paths.csv"))
    policies = [p for p in dict.fromkeys(r["policy"] for r in rows) if p]
    for policy in policies:
        mine = [r for r in rows if r["policy"] == policy and r["kind"] == "platform"]
        by_platform = {}
        for r in mine:
            by_platform.setdefault(r["name"], []).append(r)
        moving = [n for n, rs in by_platform.items()
                  if max(float(r["x_m"]) for r in rs) - min(float(r["x_m"]) for r in rs) > 1.0]
        if not moving:
            continue
        fig, (left, right) = plt.subplots(1, 2, figsize=(13, 6))
        for name, rs in by_platform.items():
            first = [r for r in rs if r["realisation"] == "0"]
            left.plot([float(r["x_m"]) for r in first], [float(r["y_m"]) for r in first], "-", lw=1.5, label=f"platform {name}")
            left.plot(float(first[0]["x_m"]), float(first[0]["y_m"]), "^", color="black")
        for name, path in target_mean_paths(rows).items():
            for ax in (left, right):
                ax.plot([x for _, x, _ in path], [y for _, _, y in path], "r-", lw=2)
                ax.plot(path[0][1], path[0][2], "ro")
        xs = [float(r["x_m"]) for r in mine if r["name"] in moving]
        ys = [float(r["y_m"]) for r in mine if r["name"] in moving]
        right.hexbin(xs, ys, gridsize=60, bins="log", cmap="Blues", mincnt=1)
        left.set_title(f"{policy}: realisation 0 (targets red)")
        right.set_title(f"{policy}: density of the moving platforms' paths, all realisations")
        for ax in (left, right):
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(True, alpha=0.3)
        left.legend(fontsize=8)
        save(fig, os.path.join(directory, f"paths_{policy}.png"))


def plot_all_run(directory):
    plot_run(directory)
    if os.path.exists(os.path.join(directory, "actions.csv")):
        plot_actions(directory)
    if os.path.exists(os.path.join(directory, "paths.csv")):
        plot_paths(directory)


def plot_sweep(table, key, metric, out):
    """METRIC of every policy against the swept KEY, with the 95% interval
    where sweep.csv has one (RMS, GOSPA); other swept keys, if any, must be
    fixed by the reader: each of their combinations is a separate line."""
    rows = read_rows(table)
    others = [k for k in rows[0].keys() if k not in ("point", key, "policy", "realisations")
              and not k.startswith(("rms", "gospa", "nees", "final"))]
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    lines = {}
    for r in rows:
        label = r["policy"] + "".join(f", {k}={r[k]}" for k in others)
        lines.setdefault(label, []).append(r)
    numeric = all(is_number(r[key]) for r in rows)
    for label, rs in lines.items():
        rs = sorted(rs, key=lambda r: float(r[key]) if numeric else r["point"])
        x = [float(r[key]) if numeric else r[key] for r in rs]
        y = [float(r[metric]) if r[metric] else math.nan for r in rs]
        if metric == "rms_position_m":
            low = [y_ - float(r["rms_ci95_low_m"]) for y_, r in zip(y, rs)]
            high = [float(r["rms_ci95_high_m"]) - y_ for y_, r in zip(y, rs)]
            ax.errorbar(x, y, yerr=[low, high], marker="o", capsize=3, label=label)
        elif metric == "gospa_m":
            ax.errorbar(x, y, yerr=[float(r["gospa_ci95_m"]) for r in rs], marker="o", capsize=3, label=label)
        else:
            ax.plot(x, y, marker="o", label=label)
    ax.set_xlabel(key)
    ax.set_ylabel(metric)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("sweep: " + metric + " (95% intervals)" if metric in ("rms_position_m", "gospa_m") else "sweep: " + metric)
    save(fig, out)


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def main(argv):
    if len(argv) == 6 and argv[1] == "sweep":
        plot_sweep(argv[2], argv[3], argv[4], argv[5])
        return 0
    commands = {"scenario": plot_scenario, "run": plot_all_run}
    if len(argv) != 3 or argv[1] not in commands:
        sys.stderr.write(__doc__)
        return 2
    commands[argv[1]](argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
