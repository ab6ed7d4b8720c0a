#!/usr/bin/python3
"""A markdown table per stress run from its summary.json: the figures issue 10
asks of the belief, per policy, with the paired GOSPA difference against the
first policy and its 95% interval.

    stress_table.py OUT_DIR [OUT_DIR ...]
"""
import json
import sys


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


if __name__ == "__main__":
    print("\n".join(table(d) for d in sys.argv[1:]))
