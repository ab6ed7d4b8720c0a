#!/usr/bin/env python3
"""The tracking figures of two builds side by side, on the hard cases.

    scripts/compare_builds.py BASE_INFOSCHED NEW_INFOSCHED [--out DIR] [--case CONFIG:RUNS[:SEED]]...
        [--base-set KEY=VALUE]... [--new-set KEY=VALUE]...

The same binary twice with --new-set (or --base-set) compares config options
instead of builds: each is passed to every run as `--set KEY=VALUE`, e.g.
--new-set tracker.ray_update.receiver_within_std=6.

Each binary runs with the core library and plugins of its own build tree
(LD_LIBRARY_PATH is set to its ../lib), so build the commit before a change
in a git worktree, or copy its build's bin/ and lib/ before rebuilding, and
compare. Both run each case with the same seed: truth, clutter and
measurement noise are keyed by realisation, so a realisation's squared error
is paired across the builds even where their closed loops part. Prints per
case and policy base -> new for RMS / PCRLB (paired), mean NEES, RMS, GOSPA
and the share right at the end, then the paired difference of the
realisations' mean squared position error (new - base, 95% interval) and how
many realisations changed at all. The default cases are the suite's hardest:
vanishing_under_platform at 400 realisations on seeds 5, 6 and 8, heavy
clutter at 400, mixed, low_detection and crossing at 100, paper B at 200.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys

DEFAULT_CASES = [
    "configs/stress/vanishing_under_platform.yaml:400:5",
    "configs/stress/vanishing_under_platform.yaml:400:6",
    "configs/stress/vanishing_under_platform.yaml:400:8",
    "configs/stress/heavy_clutter.yaml:400",
    "configs/stress/mixed.yaml:100",
    "configs/stress/low_detection.yaml:100",
    "configs/stress/crossing.yaml:100",
    "configs/paper/trajectory.yaml:200",
]


def run(binary, config, runs, seed, out, sets):
    command = [binary, "run", config, "--runs", str(runs), "--no-plot", "--out", out]
    for change in sets:
        command += ["--set", change]
    if seed is not None:
        command += ["--seed", str(seed)]
    # The core library next to the binary, not the one its run path names:
    # a copied build tree would otherwise run the tree it was copied from.
    env = dict(os.environ)
    lib = os.path.join(os.path.dirname(os.path.abspath(binary)), "..", "lib")
    env["LD_LIBRARY_PATH"] = lib + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    if done.returncode != 0:
        sys.exit(f"{binary} failed on {config}:\n{done.stderr[-2000:]}")
    summary = json.load(open(os.path.join(out, "summary.json")))
    rows = {}
    for r in csv.DictReader(open(os.path.join(out, "runs.csv"))):
        rows[(r["policy"], r["realisation"])] = float(r["mean_squared_position_error_m2"])
    return summary, rows


def paired(base_rows, new_rows, policy):
    keys = [k for k in base_rows if k[0] == policy and k in new_rows]
    diff = [new_rows[k] - base_rows[k] for k in keys]
    changed = sum(1 for d in diff if abs(d) > 1e-9)
    half = 1.96 * statistics.stdev(diff) / len(diff) ** 0.5 if len(diff) > 1 else float("nan")
    return statistics.mean(diff), half, changed, len(diff)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("base")
    parser.add_argument("new")
    parser.add_argument("--out", default="results/compare_builds")
    parser.add_argument("--case", action="append", help="CONFIG:RUNS[:SEED] (default: the hard cases)")
    parser.add_argument("--base-set", action="append", default=[], help="KEY=VALUE for the base's runs")
    parser.add_argument("--new-set", action="append", default=[], help="KEY=VALUE for the new's runs")
    args = parser.parse_args()
    for case in args.case or DEFAULT_CASES:
        parts = case.split(":")
        config, runs = parts[0], int(parts[1])
        seed = int(parts[2]) if len(parts) > 2 else None
        label = os.path.splitext(os.path.basename(config))[0] + (f", seed {seed}" if seed is not None else "")
        tag = label.replace(", seed ", "_seed_")
        base, base_rows = run(args.base, config, runs, seed, os.path.join(args.out, "base", tag), args.base_set)
        new, new_rows = run(args.new, config, runs, seed, os.path.join(args.out, "new", tag), args.new_set)
        print(f"\n### {label} ({runs} realisations; wall {base['wall_s']:.1f} -> {new['wall_s']:.1f} s)\n")
        print("| policy | RMS / PCRLB | mean NEES | RMS (m) | GOSPA (m) | right at end | MSE new − base (m², 95%) | changed |")
        print("|---|---|---|---|---|---|---|---|")
        new_by_name = {p["name"]: p for p in new["policies"]}
        for b in base["policies"]:
            n = new_by_name[b["name"]]
            cells = []
            for key, fmt in (("rms_over_pcrlb_paired", ".3f"), ("nees_mean", ".2f"), ("rms_position_m", ".2f"),
                             ("gospa_m", ".2f"), ("final_cardinality_correct", ".3f")):
                cells.append(f"{format(b[key], fmt)} → {format(n[key], fmt)}")
            mean, half, changed, count = paired(base_rows, new_rows, b["name"])
            print(f"| {b['name']} | " + " | ".join(cells) + f" | {mean:+.1f} ± {half:.1f} | {changed} / {count} |")


if __name__ == "__main__":
    main()
