#!/usr/bin/python3
"""A policy's time-averaged squared position error is below the reference
policy's, the 95% paired interval excluding zero (summary.json,
paired_vs_REF, window `all`).

    check_paired_gain.py RUN_DIR POLICY REFERENCE
"""
import json
import sys


def main(argv):
    run_dir, policy, reference = argv[1], argv[2], argv[3]
    with open(f"{run_dir}/summary.json") as f:
        summary = json.load(f)
    p = next(p for p in summary["policies"] if p["name"] == policy)
    c = p[f"paired_vs_{reference}"]["all"]
    diff, ci = c["mse_difference_m2"], c["mse_difference_ci95_m2"]
    share = diff / c["reference_rms_position_m"] ** 2
    print(f"{policy} vs {reference}: MSE difference {diff:.0f} ± {ci:.0f} m² ({100 * share:+.0f}%), "
          f"{c['realisations']} realisations")
    return 0 if diff + ci < 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
