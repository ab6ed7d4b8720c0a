#!/usr/bin/python3
"""`infosched track` on a measurement log: Windows line ends and a UTF-8
byte-order mark give the same tracks as the file as written; each malformed
row (as a careless user might edit one) exits 2 naming the file, line,
column and what is allowed, and leaves no output directory behind.

    measurement_log_test.py INFOSCHED CONFIG WORK_DIR

CONFIG: paper experiment A (static receivers S1 and S2 with aoa and tdoa).
"""
import os
import re
import shutil
import subprocess
import sys

import outcome


def main(infosched, config, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    sim = os.path.join(work, "sim")
    subprocess.run([infosched, "simulate", config, "--runs", "2", "--no-plot", "--out", sim], check=True,
                   capture_output=True)
    log = open(os.path.join(sim, "measurements.csv"), newline="").read()
    failures = []

    def track(text, name):
        path = os.path.join(work, name + ".csv")
        with open(path, "w", newline="", encoding="utf-8") as f:
            f.write(text)
        out = os.path.join(work, name)
        r = subprocess.run([infosched, "track", config, "--measurements", path, "--out", out],
                           capture_output=True, text=True)
        return r, out

    r, out = track(log, "lf")
    assert r.returncode == 0, r.stderr
    reference = open(os.path.join(out, "tracks.csv")).read()
    for name, text in [("crlf", log.replace("\n", "\r\n")), ("bom", "\ufeff" + log),
                       ("bom_crlf", "\ufeff" + log.replace("\n", "\r\n"))]:
        r, out = track(text, name)
        if r.returncode != 0 or open(os.path.join(out, "tracks.csv")).read() != reference:
            failures.append(f"{name}: exit {r.returncode}, {r.stderr.strip()} (or other tracks)")

    header, first, rest = log.split("\n", 2)
    columns = header.split(",")

    def edited(**cells):
        row = first.split(",")
        for key, value in cells.items():
            row[columns.index(key)] = value
        return "\n".join([header, ",".join(row), rest])

    cases = [
        ("negative time", edited(time_s="-1"), r"time_s: must be in \[0, 60"),
        ("time after the run", edited(time_s="1e9"), r"time_s: must be in \[0, 60"),
        ("setting for a sensor that has none", edited(setting="5"), r"setting: sensor 'aoa' takes 0 value\(s\), got 1"),
        ("tdoa orientation out of range", edited(sensor="tdoa", setting="400", value_0="1e-8"),
         r"setting: expected orientation_deg in \[0, 180\], got '400'"),
        ("tdoa without its setting", edited(sensor="tdoa", setting="", value_0="1e-8"),
         r"setting: sensor 'tdoa' takes 1 value\(s\) \(orientation_deg\), got 0"),
        ("static receiver elsewhere", edited(receiver_x_m="1001"),
         r"receiver_x_m: platform 'S1' is static at \(1000, 1000\) m"),
        ("bearing of 12.5 rad", edited(value_0="12.5"), r"value_0: outside what sensor 'aoa' can measure from here \[-3\.14159, 3\.14159\] \(an angle in radians\)"),
        ("a huge value", edited(value_0="1e308"), r"value_0: outside what sensor 'aoa' can measure"),
        ("time difference beyond the baseline", edited(sensor="tdoa", setting="0", value_0="1e-3"),
         r"value_0: outside what sensor 'tdoa' can measure"),
        ("not a number", edited(value_0="nan"), r"value_0: expected a finite number, got 'nan'"),
        ("a second value for a bearing", edited(value_1="0.3"), r"value_1: sensor 'aoa' measures one value"),
        ("unknown origin", edited(origin="T9"), r"origin: unknown 'T9'; allowed: clutter, T1"),
        ("negative realisation", edited(realisation="-1"), r"realisation: expected a whole number >= 0"),
        ("fractional realisation", edited(realisation="0.5"), r"realisation: expected a whole number >= 0"),
        ("unknown receiver", edited(receiver="S3"), r"no platform named 'S3' in the config; platforms: S1, S2"),
        ("unknown sensor", edited(sensor="radar"), r"platform 'S1' has no sensor 'radar'; its sensors: aoa, tdoa"),
        ("missing column", log.replace("receiver_y_m", "receiver_ym", 1), r":1:1: missing column 'receiver_y_m'"),
        ("a row too short", "\n".join([header, first.rsplit(",", 1)[0], rest]), r":2:1: expected 12 columns"),
    ]
    for i, (what, text, expected) in enumerate(cases):
        r, out = track(text, f"bad{i}")
        located = re.search(r"bad%d\.csv:2:\d+: " % i, r.stderr) or re.search(r"bad%d\.csv:1:1: " % i, r.stderr)
        if r.returncode != 2 or not re.search(expected, r.stderr) or not located:
            failures.append(f"{what}: exit {r.returncode}, {r.stderr.strip()[:300]}")
        if os.path.exists(out):
            failures.append(f"{what}: the output directory was created although the input was refused")
    return outcome.report(3 + len(cases), "cases", "as expected", failures, "FAILED")


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
