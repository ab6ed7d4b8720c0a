#!/usr/bin/python3
"""The tables docs/results.md quotes for the paper experiments, from the main
job's summaries (scripts/run_paper_experiments.sh): per policy the time
averages, the paired ratio to the bound, NEES, cardinality and decision
latency, and the paired MSE differences per comparison window.

    paper_tables.py RESULTS_DIR [RESULTS_DIR ...]   (markdown on stdout)
"""
import json
import sys

import stress_table  # its cell formatting, shared


def fmt(v, digits=1):
    return stress_table.fmt(v, digits)


def tables(out_dir):
    with open(f"{out_dir}/summary.json") as f:
        s = json.load(f)
    ref = s["policies"][0]["name"]
    out = [f"**{s['config']}** — {s['runs']} realisations, seed {s['seed']}, {s['threads']} threads, "
           f"{s['wall_s']:.0f} s wall; time averages from t = {s['averages_from_s']:g} s", "",
           "| policy | RMS (m) | final RMS (m) | PCRLB (m) | RMS / PCRLB (paired, 95%) | mean NEES | "
           "cardinality right at end | decision µs (median / p99) |",
           "|---|---|---|---|---|---|---|---|"]
    for p in s["policies"]:
        d = p["decision_time_us"]
        out.append(f"| {p['name']} | {fmt(p['rms_position_m'])} | {fmt(p['rms_position_final_m'])} | "
                   f"{fmt(p['pcrlb_position_m'])} | {stress_table.ratio(p)} | {fmt(p['nees_mean'], 2)} | "
                   f"{100 * p['final_cardinality_correct']:.1f}% | {fmt(d['median'], 0)} / {fmt(d['p99'], 0)} |")
    windows = list(s["policies"][0][f"paired_vs_{ref}"].keys())
    out += ["", f"Paired against {ref} (MSE difference, m², 95% interval, and as a share of {ref}'s MSE; RMS over the window, m):", "",
            "| policy | " + " | ".join(f"{w} [{s['policies'][0][f'paired_vs_{ref}'][w]['from_s']:g}, "
                                       f"{s['policies'][0][f'paired_vs_{ref}'][w]['to_s']:g}] s: RMS | MSE difference"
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
            cells += [fmt(c["rms_position_m"]), diff]
        out.append(f"| {p['name']} | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print("\n".join(tables(d) for d in sys.argv[1:]))
