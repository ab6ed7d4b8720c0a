#!/usr/bin/python3
"""Markdown tables from the summary.json of stress and paper runs: first the
scheduling gain, every scheduled policy against random (paired MSE and GOSPA
differences with their 95% intervals, the GOSPA change, decision latency);
then per run the belief's figures per policy (targets right at the end, NEES,
RMS against the bound, GOSPA and its paired difference to the first policy).

    stress_table.py OUT_DIR [OUT_DIR ...]
"""
import json
import sys

import yaml


def fmt(v, digits=2):
    return "–" if v is None else f"{v:.{digits}f}"


def ratio(p, digits=2):
    """The paired RMS/PCRLB with its 95% interval over realisations."""
    low, high = p.get("rms_over_pcrlb_paired_ci95", [None, None])
    cell = fmt(p["rms_over_pcrlb_paired"], digits)
    return cell if low is None else f"{cell} ({fmt(low, digits)}–{fmt(high, digits)})"


def table(out_dir):
    with open(f"{out_dir}/summary.json") as f:
        s = json.load(f)
    ref = s["policies"][0]["name"]
    lines = [f"**{s['config']}** — {s['runs']} realisations, seed {s['seed']}, {s['wall_s']:.0f} s wall on {s['threads']} threads",
             "",
             "| policy | final # right | NEES | RMS (m) | RMS/PCRLB (paired, 95%) | GOSPA (m) | GOSPA − " + ref + " (m, 95%) | uncovered | breaks/run | switches/run | decision median / p99 (µs) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in s["policies"]:
        c = p[f"paired_vs_{ref}"]["all"]
        diff = "–" if p["name"] == ref else f"{fmt(c['gospa_difference_m'], 1)} ± {fmt(c['gospa_difference_ci95_m'], 1)}"
        d = p["decision_time_us"]
        lines.append(f"| {p['name']} | {fmt(p['final_cardinality_correct'], 3)} | {fmt(p['nees_mean'])} | "
                     f"{fmt(p['rms_position_m'])} | {ratio(p)} | {fmt(p['gospa_m'], 1)} | {diff} | "
                     f"{fmt(p['uncovered_share'], 3)} | {fmt(p['track_breaks_per_run'])} | "
                     f"{fmt(p['label_switches_per_run'])} | {fmt(d['median'], 0)} / {fmt(d['p99'], 0)} |")
    return "\n".join(lines) + "\n"


def scheduled_policies(config_path):
    """The names of the config's policies that have a reward (None: unknown)."""
    try:
        with open(config_path) as f:
            config = yaml.safe_load(f)
    except OSError:
        return None
    return {p["name"] for p in config.get("policies", []) if p.get("reward")}


def gain_rows(out_dir):
    """One row per scheduled policy of a run that has a policy named random."""
    with open(f"{out_dir}/summary.json") as f:
        s = json.load(f)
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
        rows.append(f"| {s['config']} | {p['name']} | {fmt(mse, 0)} ± {fmt(mse_ci, 0)} | "
                    f"{fmt(gospa, 1)} ± {fmt(gospa_ci, 1)} | {fmt(change, 0)}% | {both} | "
                    f"{fmt(d['median'], 0)} / {fmt(d['p99'], 0)} |")
    return rows


def gain_table(out_dirs):
    lines = ["**Scheduling gain against random** (paired over the realisations, from each config's "
             "averaging start; 95% intervals)",
             "",
             "| config | policy | MSE − random (m²) | GOSPA − random (m) | GOSPA change | both below 0 | "
             "decision median / p99 (µs) |",
             "|---|---|---|---|---|---|---|"]
    for d in out_dirs:
        lines += gain_rows(d)
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(gain_table(sys.argv[1:]))
    print("\n".join(table(d) for d in sys.argv[1:]))
