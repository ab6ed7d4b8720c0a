#!/usr/bin/python3
"""Checks the statistics of `infosched simulate` output against the config:
pulse intervals per (receiver, target) against the scan period, and the noise
of each sensor type against its configured sigma.

    check_simulation.py DIR SCAN_PERIOD_S SENSOR=SIGMA[:UNIT] ...   (UNIT deg or ns)
"""
import csv
import math
import statistics
import sys


def main(argv):
    directory, scan = argv[1], float(argv[2])
    sigmas = {}
    for spec in argv[3:]:
        name, value = spec.split("=")
        number, unit = value.split(":")
        sigmas[name] = float(number) * (math.pi / 180 if unit == "deg" else 1e-9)
    with open(f"{directory}/measurements.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["origin"] != "clutter"]
    failures = []
    times = {}
    for r in rows:
        times.setdefault((r["realisation"], r["receiver"], r["origin"]), []).append(float(r["time_s"]))
    intervals = [b - a for ts in times.values() for a, b in zip(ts, ts[1:])]
    median = statistics.median(intervals)
    print(f"{len(intervals)} pulse intervals, median {median:.4f} s (scan period {scan} s)")
    if abs(median - scan) > 0.02 * scan:
        failures.append(f"median interval {median} s is not the scan period {scan} s")
    for sensor, sigma in sigmas.items():
        errors = []
        for r in rows:
            if r["sensor"] != sensor:
                continue
            e = float(r["value_0"]) - float(r["true_value_0"])
            if sensor == "aoa":
                e = math.atan2(math.sin(e), math.cos(e))
            errors.append(e)
        if len(errors) < 50:
            failures.append(f"only {len(errors)} {sensor} measurements")
            continue
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        mean = sum(errors) / len(errors)
        tolerance = 4.0 / math.sqrt(2.0 * len(errors))  # 4 standard errors of a std ratio
        print(f"{sensor}: {len(errors)} measurements, noise std / sigma = {rms / sigma:.4f} "
              f"(tolerance {tolerance:.4f}), mean / sigma = {mean / sigma:.4f}")
        if abs(rms / sigma - 1.0) > tolerance:
            failures.append(f"{sensor} noise std {rms} is not sigma {sigma}")
        if abs(mean) > 4.0 * sigma / math.sqrt(len(errors)):
            failures.append(f"{sensor} noise mean {mean} is biased")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
