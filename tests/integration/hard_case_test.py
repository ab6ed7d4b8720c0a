#!/usr/bin/python3
"""Replays each recorded hard case (tests/configs/hard_cases/cases.json) with
`infosched track --score` and checks its RMS and mean NEES.

    hard_case_test.py INFOSCHED CASES_DIR OUT_DIR
"""
import json
import os
import subprocess
import sys


def main(argv):
    program, cases_dir, out = argv[1:4]
    with open(os.path.join(cases_dir, "cases.json")) as f:
        cases = json.load(f)
    failed = False
    for case in cases:
        case_out = os.path.join(out, case["name"])
        subprocess.run([program, "track", os.path.join(cases_dir, case["config"]), "--measurements",
                        os.path.join(cases_dir, case["log"]), "--out", case_out, "--score"],
                       stdout=subprocess.DEVNULL, check=True)
        with open(os.path.join(case_out, "summary.json")) as f:
            summary = json.load(f)
        rms, nees = summary["rms_position_m"], summary["nees_mean"]
        ok = rms <= case["max_rms_m"] and nees <= case["max_nees"]
        print(f"{'ok  ' if ok else 'FAIL'} {case['name']}: RMS {rms:.2f} m (at most {case['max_rms_m']}), "
              f"mean NEES {nees:.2f} (at most {case['max_nees']})")
        if not ok:
            print(f"     {case['why']}")
        failed = failed or not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
