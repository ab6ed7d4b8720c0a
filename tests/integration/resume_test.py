#!/usr/bin/python3
"""Interrupt `infosched run` midway (SIGKILL), resume it, and check the
summary equals an uninterrupted run's (all but the timing figures).

    resume_test.py INFOSCHED CONFIG OUT_DIR RUNS
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

TIMING = {"wall_s", "cpu_s", "decision_time_us", "peak_memory_mb"}


def strip(summary):
    summary = {k: v for k, v in summary.items() if k not in TIMING}
    summary["policies"] = [{k: v for k, v in p.items() if k not in TIMING} for p in summary["policies"]]
    return summary


def main(argv):
    program, config, out, runs = argv[1], argv[2], argv[3], argv[4]
    whole, broken = os.path.join(out, "whole"), os.path.join(out, "interrupted")
    shutil.rmtree(out, ignore_errors=True)
    base = [program, "run", config, "--runs", runs, "--threads", "2", "--no-plot",
            "--policy", "random", "--policy", "scheduled"]
    subprocess.run(base + ["--out", whole], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    records = os.path.join(broken, "records")
    proc = subprocess.Popen(base + ["--out", broken], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    killed = False
    while time.time() < deadline and proc.poll() is None:
        if os.path.isdir(records) and len([f for f in os.listdir(records) if f.endswith(".json")]) >= 3:
            proc.send_signal(signal.SIGKILL)
            killed = True
            break
        time.sleep(0.01)
    proc.wait()
    done = sorted(f for f in os.listdir(records) if f.endswith(".json"))
    # The test means something only if the kill really interrupted the run.
    if not killed or proc.returncode != -signal.SIGKILL or len(done) >= int(runs):
        print(f"FAIL: the run was not interrupted (exit {proc.returncode}, {len(done)} of {runs} records); "
              "give it more realisations")
        return 1
    if os.path.exists(os.path.join(broken, "summary.json")):
        print("FAIL: a killed run left a summary.json")
        return 1
    print(f"killed with {len(done)} of {runs} records")
    result = subprocess.run(base + ["--out", broken, "--resume"], check=True, capture_output=True, text=True)
    resumed = [line for line in result.stdout.splitlines() if line.startswith("resumed ")]
    print(resumed[0] if resumed else "no 'resumed' line")
    if not resumed or int(resumed[0].split()[1]) != len(done):
        print(f"FAIL: the resumed run should reuse the {len(done)} records the killed run left")
        return 1
    with open(os.path.join(whole, "summary.json")) as f:
        a = strip(json.load(f))
    with open(os.path.join(broken, "summary.json")) as f:
        b = strip(json.load(f))
    if a != b:
        print("FAIL: the resumed summary differs from the uninterrupted one")
        print(json.dumps(a, indent=1)[:3000])
        print(json.dumps(b, indent=1)[:3000])
        return 1
    leftovers = [f for f in os.listdir(records) if f.endswith(".partial")]
    if leftovers:
        print("note: partial files left by the kill:", leftovers)
    print("resumed summary equals the uninterrupted one")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
