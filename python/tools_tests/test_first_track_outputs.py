"""Time to first track end to end: a run of a config with a target that
appears mid-run writes it to summary.json and runs.csv, and the stress table
shows it; a config whose one target never appears counts none."""
import csv
import json
import os
import subprocess

import pytest

from infosched_tools import studies, tables


def run(config, out, runs=2, sets=()):
    binary = os.environ.get("INFOSCHED_BIN")
    if not binary:
        pytest.skip("INFOSCHED_BIN not set (ctest sets it)")
    done = subprocess.run([binary, "run", os.path.join(studies.ROOT, config), "--runs", str(runs), "--no-plot",
                           "--out", str(out)] + [a for change in sets for a in ("--set", change)],
                          capture_output=True, text=True,
                          env=studies.own_build(os.path.dirname(binary)))
    assert done.returncode == 0, done.stderr
    return json.load(open(out / "summary.json"))


def test_a_target_appearing_mid_run_has_its_time_to_first_track_in_every_output(tmp_path):
    # configs/stress/mixed.yaml: T2 appears at 25 s, and here T1 at 5 s (two
    # per realisation, so runs.csv's mean over them is not their sum).
    s = run("configs/stress/mixed.yaml", tmp_path / "mixed", sets=["scenario.targets[T1].appear_s=5"])
    for p in s["policies"]:
        t = p["time_to_first_track"]
        assert t["appearing_targets"] == 4, p["name"]
        assert t["never_tracked_share"] == 0.0 and 0.0 <= t["mean_s"] < 65.0
    rows = list(csv.DictReader(open(tmp_path / "mixed" / "runs.csv")))
    assert all(float(r["first_track_delay_s"]) >= 0.0 for r in rows)
    mean = sum(float(r["first_track_delay_s"]) for r in rows if r["policy"] == "random") / 2  # both tracked
    assert s["policies"][0]["time_to_first_track"]["mean_s"] == pytest.approx(mean, rel=1e-9)
    assert "first track (s, 95%)" in tables.stress_table(str(tmp_path / "mixed"))


def test_a_target_that_appears_after_the_run_is_not_counted(tmp_path):
    s = run("configs/stress/clutter_only.yaml", tmp_path / "clutter")
    for p in s["policies"]:
        assert p["time_to_first_track"]["appearing_targets"] == 0
        assert p["time_to_first_track"]["mean_s"] is None
    assert "first track" not in tables.stress_table(str(tmp_path / "clutter"))
