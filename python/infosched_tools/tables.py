"""Markdown tables from the outputs of `infosched run` and `infosched sweep`:
a run's folder (summary.json, runs.csv) or a sweep's (sweep.csv and one
folder per point). The studies' pages (pages.py) are made of these.

    python3 -m infosched_tools.tables stress RUN_DIR [RUN_DIR ...]
    python3 -m infosched_tools.tables paper RUN_DIR [RUN_DIR ...]
    python3 -m infosched_tools.tables nees-spread RUNS_CSV
"""
import csv
import json
import math
import os
import statistics
import sys

import yaml


def fmt(v, digits=2):
    return "–" if v is None else f"{v:.{digits}f}"


def summary(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)


def runs_rows(run_dir, policy=None):
    with open(os.path.join(run_dir, "runs.csv")) as f:
        return [r for r in csv.DictReader(f) if policy is None or r["policy"] == policy]


def policy_summary(s, name):
    return next(p for p in s["policies"] if p["name"] == name)


def ratio(p, digits=2):
    """The paired RMS/PCRLB with its 95% interval over realisations."""
    low, high = p.get("rms_over_pcrlb_paired_ci95", [None, None])
    cell = fmt(p["rms_over_pcrlb_paired"], digits)
    return cell if low is None else f"{cell} ({fmt(low, digits)}–{fmt(high, digits)})"


def mean_interval(values):
    """Mean and the half-width of its 95% interval."""
    half = 1.96 * statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else math.nan
    return statistics.fmean(values), half


def stress_table(run_dir, label=None):
    """Per policy the belief's figures, the first policy the reference;
    `label` names the config (default: the one the run read)."""
    s = summary(run_dir)
    ref = s["policies"][0]["name"]
    appearing = any(p.get("time_to_first_track", {}).get("appearing_targets") for p in s["policies"])
    lines = [f"**{label or s['config']}** — {s['runs']} realisations, seed {s['seed']}, {s['wall_s']:.0f} s wall on {s['threads']} threads",
             "",
             "| policy | final # right | NEES | RMS (m) | RMS/PCRLB (paired, 95%) | GOSPA (m) | GOSPA − " + ref + " (m, 95%) | uncovered | breaks/run | switches/run | decision median / p99 (µs) |"
             + (" first track (s, 95%) | never tracked |" if appearing else ""),
             "|---|---|---|---|---|---|---|---|---|---|---|" + ("---|---|" if appearing else "")]
    for p in s["policies"]:
        c = p[f"paired_vs_{ref}"]["all"]
        diff = "–" if p["name"] == ref else f"{fmt(c['gospa_difference_m'], 1)} ± {fmt(c['gospa_difference_ci95_m'], 1)}"
        d = p["decision_time_us"]
        lines.append(f"| {p['name']} | {fmt(p['final_cardinality_correct'], 3)} | {fmt(p['nees_mean'])} | "
                     f"{fmt(p['rms_position_m'])} | {ratio(p)} | {fmt(p['gospa_m'], 1)} | {diff} | "
                     f"{fmt(p['uncovered_share'], 3)} | {fmt(p['track_breaks_per_run'])} | "
                     f"{fmt(p['label_switches_per_run'])} | {fmt(d['median'], 0)} / {fmt(d['p99'], 0)} |"
                     + (first_track_cells(p) if appearing else ""))
    return "\n".join(lines) + "\n"


def first_track_cells(p):
    """Time to the first track of targets that appear mid-run, and the share never tracked."""
    t = p.get("time_to_first_track", {})
    return f" {fmt(t.get('mean_s'), 1)} ± {fmt(t.get('ci95_s'), 1)} | {fmt(t.get('never_tracked_share'), 3)} |"


def scheduled_policies(config_path):
    """The names of the config's policies that have a reward (None: unknown)."""
    try:
        with open(config_path) as f:
            config = yaml.safe_load(f)
    except OSError:
        return None
    return {p["name"] for p in config.get("policies", []) if p.get("reward")}


def gain_rows(run_dir, label=None):
    """One row per scheduled policy of a run that has a policy named random."""
    s = summary(run_dir)
    scheduled = scheduled_policies(s["config"])
    rows = []
    for p in s["policies"]:
        c = p.get("paired_vs_random", {}).get("all")
        if p["name"] == "random" or c is None or (scheduled is not None and p["name"] not in scheduled):
            continue
        gospa, gospa_ci = c["gospa_difference_m"], c["gospa_difference_ci95_m"]
        mse, mse_ci = c["mse_difference_m2"], c["mse_difference_ci95_m2"]
        both = "yes" if mse + mse_ci < 0 and gospa + gospa_ci < 0 else "no"
        change = 100.0 * gospa / c["reference_gospa_m"] if c["reference_gospa_m"] else None
        d = p["decision_time_us"]
        random = policy_summary(s, "random")
        first = [q.get("time_to_first_track", {}) for q in (p, random)]
        found = "–" if not first[0].get("appearing_targets") else \
            f"{fmt(first[0].get('mean_s'), 1)} / {fmt(first[1].get('mean_s'), 1)}"
        rows.append(f"| {label or s['config']} | {p['name']} | {fmt(mse, 0)} ± {fmt(mse_ci, 0)} | "
                    f"{fmt(gospa, 1)} ± {fmt(gospa_ci, 1)} | {fmt(change, 0)}% | {both} | {found} | "
                    f"{fmt(d['median'], 0)} / {fmt(d['p99'], 0)} |")
    return rows


def gain_table(run_dirs, labels=None):
    """The scheduling gain: every scheduled policy against random."""
    lines = ["**Scheduling gain against random** (paired over the realisations, from each config's "
             "averaging start; 95% intervals)",
             "",
             "| config | policy | MSE − random (m²) | GOSPA − random (m) | GOSPA change | both below 0 | "
             "first track, policy / random (s) | decision median / p99 (µs) |",
             "|---|---|---|---|---|---|---|---|"]
    for d, label in zip(run_dirs, labels or [None] * len(run_dirs)):
        lines += gain_rows(d, label)
    return "\n".join(lines) + "\n"


def paper_table(run_dir, label=None):
    """A paper experiment: time averages, the paired ratio to the bound, NEES,
    cardinality and latency, then the paired MSE differences per window."""
    s = summary(run_dir)
    ref = s["policies"][0]["name"]
    out = [f"**{label or s['config']}** — {s['runs']} realisations, seed {s['seed']}, {s['threads']} threads, "
           f"{s['wall_s']:.0f} s wall; time averages from t = {s['averages_from_s']:g} s", "",
           "| policy | RMS (m) | final RMS (m) | PCRLB (m) | RMS / PCRLB (paired, 95%) | mean NEES | "
           "cardinality right at end | decision µs (median / p99) |",
           "|---|---|---|---|---|---|---|---|"]
    for p in s["policies"]:
        d = p["decision_time_us"]
        out.append(f"| {p['name']} | {fmt(p['rms_position_m'], 1)} | {fmt(p['rms_position_final_m'], 1)} | "
                   f"{fmt(p['pcrlb_position_m'], 1)} | {ratio(p)} | {fmt(p['nees_mean'], 2)} | "
                   f"{100 * p['final_cardinality_correct']:.1f}% | {fmt(d['median'], 0)} / {fmt(d['p99'], 0)} |")
    first = s["policies"][0][f"paired_vs_{ref}"]
    windows = list(first.keys())
    out += ["", f"Paired against {ref} (MSE difference, m², 95% interval, and as a share of {ref}'s MSE; RMS over the window, m):", "",
            "| policy | " + " | ".join(f"{w} [{first[w]['from_s']:g}, {first[w]['to_s']:g}] s: RMS | MSE difference"
                                       for w in windows) + " |",
            "|---|" + "---|---|" * len(windows)]
    for p in s["policies"]:
        cells = []
        for w in windows:
            c = p[f"paired_vs_{ref}"][w]
            ref_mse = c["reference_rms_position_m"] ** 2
            diff = "—" if p["name"] == ref else (
                f"{c['mse_difference_m2']:.0f} ± {c['mse_difference_ci95_m2']:.0f} "
                f"({100 * c['mse_difference_m2'] / ref_mse:+.0f} ± {100 * c['mse_difference_ci95_m2'] / ref_mse:.0f}%)")
            cells += [fmt(c["rms_position_m"], 1), diff]
        out.append(f"| {p['name']} | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def nees_spread(runs_csv):
    """Per policy how the mean NEES spreads over realisations: the mean, the
    median, the five largest and the mean without them (summary.json's mean
    NEES weighs time bins, not realisations, so it differs a little)."""
    by_policy = {}
    with open(runs_csv) as f:
        for row in csv.DictReader(f):
            value = float(row["nees_mean"]) if row["nees_mean"] else math.nan
            if math.isfinite(value):
                by_policy.setdefault(row["policy"], []).append((value, int(row["realisation"])))
    lines = ["| policy | realisations | mean NEES | median | five largest (realisation: NEES) | mean without them |",
             "|---|---|---|---|---|---|"]
    for policy, pairs in by_policy.items():
        values = [v for v, _ in pairs]
        largest = sorted(pairs, reverse=True)[:5]
        rest = sorted(values)[:-5] if len(values) > 5 else values
        shown = ", ".join(f"{r}: {v:.0f}" for v, r in largest)
        lines.append(f"| {policy} | {len(values)} | {statistics.fmean(values):.2f} | {statistics.median(values):.2f} | "
                     f"{shown} | {statistics.fmean(rest):.2f} |")
    return "\n".join(lines) + "\n"


def sweep_points(sweep_dir):
    """A sweep's points in order: (folder name, variant or None) from sweep.csv."""
    seen = []
    with open(os.path.join(sweep_dir, "sweep.csv")) as f:
        for row in csv.DictReader(f):
            key = (row["point"], row.get("variant"))
            if key not in seen:
                seen.append(key)
    return seen


def variants_table(sweep_dir, title):
    """Per variant of a sweep and policy the tracking figures and the wall."""
    lines = [f"### {title}", "",
             "| variant | policy | right at end | mean NEES | RMS (m) | RMS / PCRLB (paired) | GOSPA (m) | breaks / run | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for point, variant in sweep_points(sweep_dir):
        s = summary(os.path.join(sweep_dir, point))
        for p in s["policies"]:
            cells = [p["final_cardinality_correct"], p["nees_mean"], p["rms_position_m"],
                     p["rms_over_pcrlb_paired"], p["gospa_m"], p["track_breaks_per_run"]]
            shown = ["–" if c is None else f"{c:.2f}" for c in cells]
            lines.append(f"| {variant or point} | {p['name']} | " + " | ".join(shown) + f" | {s['wall_s']:.1f} |")
    return "\n".join(lines) + "\n"


def main(argv):
    kind, paths = argv[0], argv[1:]
    if kind == "stress":
        print(gain_table(paths))
        print("\n".join(stress_table(d) for d in paths))
    elif kind == "paper":
        print("\n".join(paper_table(d) for d in paths))
    elif kind == "nees-spread":
        print(nees_spread(paths[0]))
    else:
        sys.exit(f"unknown table '{kind}': stress, paper or nees-spread")


if __name__ == "__main__":
    main(sys.argv[1:])
