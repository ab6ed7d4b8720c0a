"""infosched.Scheduler: the live loop of `infosched serve` from Python. A
run's measurements fed to it get that run's decisions; a bad measurement
raises and changes nothing; the calls and the JSON lines are one loop."""
import csv
import json
import os
import subprocess

import pytest

import infosched

SOURCE = os.environ["INFOSCHED_SOURCE_DIR"]
BIN = os.environ["INFOSCHED_BIN"]
PAPER_B = os.path.join(SOURCE, "configs", "paper", "trajectory.yaml")


def offline(tmp_path):
    out = tmp_path / "offline"
    subprocess.run([BIN, "simulate", PAPER_B, "--policy", "scheduled", "--runs", "1", "--tracks", "--no-plot",
                    "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "measurements.csv") as f:
        measurements = list(csv.DictReader(f))
    with open(out / "platforms.csv") as f:
        samples = list(csv.DictReader(f))
    return measurements, samples


def feed(scheduler, row):
    setting = [float(v) for v in row["setting"].split(";")] if row["setting"] else []
    scheduler.measurement(float(row["time_s"]), row["receiver"], row["sensor"], [float(row["value_0"])], setting)


def test_a_runs_measurements_get_that_runs_decisions(tmp_path):
    measurements, samples = offline(tmp_path)
    scheduler = infosched.Scheduler(PAPER_B, policy="scheduled")
    assert scheduler.policy == "scheduled"
    decisions = [scheduler.decide(0.0)]
    for row in measurements:
        feed(scheduler, row)
        decisions.append(scheduler.decide(float(row["time_s"])))
    differ = 0
    for s in samples:
        t = float(s["time_s"])
        in_force = [d for d in decisions if d["time_s"] <= t][-1]
        action = next(a for a in in_force["actions"] if a["platform"] == s["platform"])
        if abs(action["velocity"][0] - float(s["vx_mps"])) > 1e-9 or abs(action["velocity"][1] - float(s["vy_mps"])) > 1e-9:
            differ += 1
    assert differ == 0
    tracks = scheduler.tracks(float(measurements[-1]["time_s"]))
    assert len(tracks) == 2
    assert all(len(t["mean"]) == 4 and len(t["covariance"]) == 4 and t["existence"] >= 0.5 for t in tracks)


def test_a_bad_measurement_raises_and_changes_nothing(tmp_path):
    measurements, _ = offline(tmp_path)
    good, plain = infosched.Scheduler(PAPER_B, "scheduled"), infosched.Scheduler(PAPER_B, "scheduled")
    row = measurements[0]
    with pytest.raises(infosched.Error, match="no platform named 'nowhere'"):
        good.measurement(float(row["time_s"]), "nowhere", row["sensor"], [0.0])
    with pytest.raises(infosched.Error, match="outside what sensor 'aoa' can measure"):
        good.measurement(float(row["time_s"]), row["receiver"], row["sensor"], [4.0])
    for scheduler in (good, plain):
        for r in measurements[:10]:
            feed(scheduler, r)
    t = float(measurements[9]["time_s"])
    assert good.tracks(t) == plain.tracks(t)
    with pytest.raises(infosched.Error, match="earlier than"):
        good.measurement(float(row["time_s"]), row["receiver"], row["sensor"], [0.0])


def test_the_calls_and_the_json_lines_are_one_loop(tmp_path):
    measurements, _ = offline(tmp_path)
    calls, lines = infosched.Scheduler(PAPER_B, "scheduled"), infosched.Scheduler(PAPER_B, "scheduled")
    for n, row in enumerate(measurements[:30]):
        feed(calls, row)
        lines.handle(json.dumps({"type": "measurement", "time_s": float(row["time_s"]), "platform": row["receiver"],
                                 "sensor": row["sensor"], "value": [float(row["value_0"])]}), n + 1)
        t = float(row["time_s"])
        by_call = calls.decide(t)
        by_line = json.loads(lines.handle(json.dumps({"type": "decide", "time_s": t}), n + 1))
        assert [a["velocity"] for a in by_call["actions"]] == [a["velocity"] for a in by_line["actions"]]
