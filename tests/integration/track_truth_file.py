#!/usr/bin/python3
"""`infosched track --truth FILE`: scoring a replay against simulate's own
truth.csv gives the figures that scoring against the config's truth gives
(the file holds the truth at every truth step, the metric times among them,
written exactly), without the bound; a realisation the file leaves out is
scored as having no target, with a warning; a malformed file is refused
naming its line and column.

usage: track_truth_file.py INFOSCHED CONFIG POLICY OUTDIR"""
import json
import os
import subprocess
import sys

FIGURES = ["rms_position_m", "rms_position_final_m", "ospa_m", "gospa_m", "nees_mean", "cardinality_error",
           "final_cardinality_correct", "track_breaks_per_run", "label_switches_per_run", "uncovered_share"]


def run(*args, expect=0):
    done = subprocess.run(list(args), capture_output=True, text=True)
    if done.returncode != expect:
        sys.exit(f"{' '.join(args)}: exit {done.returncode}, expected {expect}\n{done.stdout}{done.stderr}")
    return done


def main():
    infosched, config, policy, out = sys.argv[1:5]
    sim = os.path.join(out, "sim")
    run(infosched, "simulate", config, "--policy", policy, "--runs", "3", "--no-plot", "--out", sim)
    log, truth = os.path.join(sim, "measurements.csv"), os.path.join(sim, "truth.csv")
    run(infosched, "track", config, "--measurements", log, "--out", os.path.join(out, "config"), "--score")
    run(infosched, "track", config, "--measurements", log, "--out", os.path.join(out, "file"), "--truth", truth)
    a, b = (json.load(open(os.path.join(out, d, "summary.json"))) for d in ("config", "file"))
    problems = []
    for key in FIGURES:
        if abs(a[key] - b[key]) > 1e-9 * max(1.0, abs(a[key])):
            problems.append(f"{key}: {a[key]} against the config's truth, {b[key]} against the file")
    if b["pcrlb_position_m"] is not None or b["truth"] != truth or a["truth"] != "config":
        problems.append(f"bound {b['pcrlb_position_m']}, truth {b['truth']!r} / {a['truth']!r}")
    # Realisation 1 left out: scored with no target, and said.
    with open(truth) as f:
        rows = f.read().splitlines()
    partial = os.path.join(out, "partial_truth.csv")
    with open(partial, "w") as f:
        f.write("\n".join([rows[0]] + [r for r in rows[1:] if not r.startswith("1,")]) + "\n")
    done = run(infosched, "track", config, "--measurements", log, "--out", os.path.join(out, "partial"), "--truth",
               partial)
    if "no row of realisation(s) 1: scored as having no target" not in done.stderr:
        problems.append(f"no warning for the missing realisation: {done.stderr!r}")
    # A row whose time goes back.
    bad = os.path.join(out, "bad_truth.csv")
    with open(bad, "w") as f:
        f.write(rows[0] + "\n0,2,T1,0,0,0,0\n0,1,T1,0,0,0,0\n")
    done = run(infosched, "track", config, "--measurements", log, "--out", os.path.join(out, "bad"), "--truth", bad,
               expect=2)
    if "bad_truth.csv:3:" not in done.stderr or "goes backwards" not in done.stderr:
        problems.append(f"bad truth file: {done.stderr!r}")
    for p in problems:
        print(p, file=sys.stderr)
    print("scored against the file as against the config" if not problems else "")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
