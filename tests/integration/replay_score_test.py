#!/usr/bin/python3
"""`infosched track --score` on `simulate`'s measurements scores the same as
`infosched run` of the same config (fixed policy, same seed and realisations).

    replay_score_test.py INFOSCHED CONFIG OUT_DIR
"""
import json
import math
import subprocess
import sys


def main(argv):
    program, config, out = argv[1:4]
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "check": True}
    subprocess.run([program, "simulate", config, "--runs", "8", "--out", f"{out}/sim", "--no-plot"], **quiet)
    subprocess.run([program, "track", config, "--measurements", f"{out}/sim/measurements.csv",
                    "--out", f"{out}/replay", "--score"], **quiet)
    subprocess.run([program, "run", config, "--runs", "8", "--out", f"{out}/run", "--no-plot"], **quiet)
    with open(f"{out}/replay/summary.json") as f:
        replay = json.load(f)
    with open(f"{out}/run/summary.json") as f:
        run = json.load(f)["policies"][0]
    failed = False
    for key in ("rms_position_m", "rms_position_final_m", "pcrlb_position_m", "ospa_m", "nees_mean"):
        a, b = replay[key], run[key]
        ok = math.isclose(a, b, rel_tol=1e-9)
        print(f"{'ok  ' if ok else 'FAIL'} {key}: replay {a}, run {b}")
        failed = failed or not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
