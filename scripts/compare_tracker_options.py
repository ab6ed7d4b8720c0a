#!/usr/bin/python3
"""Runs configs under tracker option variants and prints one markdown table
per config: per variant and policy the tracking figures (RMS / PCRLB, NEES,
RMS, GOSPA, cardinality) and the wall time.

    compare_tracker_options.py [--runs N] [--from-s T] [--bin BIN] [--out DIR]
        --variant NAME=KEY:VALUE,KEY:VALUE ... CONFIG...

A variant's keys are tracker options (a dotted key such as
ray_update.enabled:false is tracker.ray_update.enabled); a variant with no
keys (NAME=) runs the config as it is. --from-s sets metrics.average_from_s.
Each run is `infosched run CONFIG --runs N --threads 2 --no-plot --out
OUT/NAME_VARIANT --set tracker.KEY=VALUE ...` (OUT default
results/tracker_options), which writes the config it ran there.
"""
import argparse
import json
import os
import subprocess


def variant_sets(spec, from_s):
    sets = []
    for item in filter(None, spec.split(",")):
        key, value = item.split(":", 1)
        sets += ["--set", f"tracker.{key}={value}"]
    if from_s is not None:
        sets += ["--set", f"metrics.average_from_s={from_s}"]
    return sets


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--from-s", type=float)
    parser.add_argument("--bin", default="build/default/bin/infosched")
    parser.add_argument("--out", default="results/tracker_options")
    parser.add_argument("--variant", action="append", required=True)
    parser.add_argument("configs", nargs="+")
    args = parser.parse_args()
    variants = [v.split("=", 1) for v in args.variant]
    os.makedirs(args.out, exist_ok=True)
    for config in args.configs:
        name = os.path.splitext(os.path.basename(config))[0]
        print(f"\n### {name} ({args.runs} realisations)\n")
        print("| variant | policy | right at end | mean NEES | RMS (m) | RMS / PCRLB (paired) | GOSPA (m) | breaks / run | wall (s) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for vname, spec in variants:
            out = os.path.join(args.out, f"{name}_{vname}")
            subprocess.run([args.bin, "run", config, "--runs", str(args.runs), "--threads", "2", "--no-plot",
                            "--out", out] + variant_sets(spec, args.from_s),
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            summary = json.load(open(os.path.join(out, "summary.json")))
            for p in summary["policies"]:
                cells = [p["final_cardinality_correct"], p["nees_mean"], p["rms_position_m"],
                         p["rms_over_pcrlb_paired"], p["gospa_m"], p["track_breaks_per_run"]]
                shown = ["–" if c is None else f"{c:.2f}" for c in cells]
                print(f"| {vname} | {p['name']} | " + " | ".join(shown) + f" | {summary['wall_s']:.1f} |")


if __name__ == "__main__":
    main()
