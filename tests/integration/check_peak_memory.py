#!/usr/bin/python3
"""Peak memory of `infosched run` does not grow with the number of
realisations: two runs of the same config, N and 10 N realisations, each
reporting its own peak resident memory (getrusage) in summary.json.

    check_peak_memory.py INFOSCHED CONFIG POLICY N WORK_DIR MAX_MB
"""
import json
import os
import subprocess
import sys


def peak(infosched, config, policy, runs, out):
    subprocess.run([infosched, "run", config, "--policy", policy, "--runs", str(runs), "--threads", "2",
                    "--no-plot", "--out", out], check=True, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["peak_memory_mb"]


def main(infosched, config, policy, n, work, max_mb):
    n, max_mb = int(n), float(max_mb)
    small = peak(infosched, config, policy, n, os.path.join(work, "small"))
    large = peak(infosched, config, policy, 10 * n, os.path.join(work, "large"))
    print(f"peak memory: {small:.1f} MB for {n} realisations, {large:.1f} MB for {10 * n}")
    ok = large <= 1.2 * small and large <= max_mb
    if not ok:
        print(f"FAILED: expected at most 1.2 x {small:.1f} MB and at most {max_mb} MB")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
