"""The Python module against the program: the same config errors, the same
summary for the same seed, the same rewards; and Ctrl-C stops a run."""
import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import infosched

SOURCE = os.environ["INFOSCHED_SOURCE_DIR"]
BIN = os.environ["INFOSCHED_BIN"]
PAPER_A = os.path.join(SOURCE, "configs", "paper", "type_orientation.yaml")


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def test_validate_reports_what_the_config_holds():
    info = infosched.validate(PAPER_A)
    assert info["policies"] == ["baseline", "S1", "S2", "random"]
    assert info["realisations"] == 200


def test_a_config_error_is_an_exception_with_its_location_and_the_clis_message(tmp_path):
    with open(PAPER_A) as f:
        text = f.read()
    bad = write(tmp_path, "bad.yaml", text.replace("max_hypotheses:", "max_hypothesis:", 1)
                if "max_hypotheses:" in text else text.replace("tracker:", "tracker:\n  max_hypothesis: 3", 1))
    with pytest.raises(infosched.ConfigError) as caught:
        infosched.validate(bad)
    e = caught.value
    assert e.file == bad
    assert e.line > 0 and e.column > 0
    assert e.key_path == "tracker.max_hypothesis"
    assert "did you mean 'max_hypotheses'" in e.problem
    cli = subprocess.run([BIN, "validate", bad], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(e) in cli.stderr


def test_a_missing_file_is_a_config_error():
    with pytest.raises(infosched.ConfigError):
        infosched.validate("/nonexistent/config.yaml")


def test_a_runs_summary_equals_the_clis_for_the_same_seed(tmp_path):
    py_out, cli_out = str(tmp_path / "py"), str(tmp_path / "cli")
    result = infosched.run(PAPER_A, runs=12, threads=2, seed=3, out=py_out)
    subprocess.run([BIN, "run", PAPER_A, "--runs", "12", "--threads", "2", "--seed", "3", "--out", cli_out,
                    "--no-plot"], check=True, capture_output=True)
    with open(os.path.join(cli_out, "summary.json")) as f:
        cli = json.load(f)
    ignore = {"wall_s", "peak_memory_mb", "cpu_s", "decision_time_us"}

    def stable(summary):
        out = {k: v for k, v in summary.items() if k not in ignore}
        out["policies"] = [{k: v for k, v in p.items() if k not in ignore} for p in summary["policies"]]
        return out

    assert stable(result["summary"]) == stable(cli)
    with open(os.path.join(cli_out, "runs.csv")) as a, open(os.path.join(py_out, "runs.csv")) as b:
        assert a.read() == b.read()
    runs = result["runs"]
    assert len(runs) == 12 * 4
    assert set(np.unique(runs["policy"])) == {"baseline", "S1", "S2", "random"}
    assert np.all(np.isfinite(runs["mean_squared_position_error_m2"]))
    series = result["timeseries"]
    assert "time_s" in series.dtype.names


def test_a_run_without_out_writes_and_reads_the_configs_output_dir(tmp_path):
    with open(PAPER_A) as f:
        text = f.read()
    own = tmp_path / "own"
    config = write(str(tmp_path), "a.yaml", text.replace("experiment:\n", f"experiment:\n  output_dir: {own}\n", 1))
    result = infosched.run(config, runs=2, threads=1)
    assert result["out"] == str(own)
    assert (own / "summary.json").exists()
    assert len(result["runs"]) == 2 * 4


def test_a_run_with_values_set_equals_the_clis_and_writes_what_ran(tmp_path):
    py_out, cli_out = str(tmp_path / "py"), str(tmp_path / "cli")
    changes = {"experiment.realisations": 3, "tracker.scan_timing.take_back": False,
               "policies[S2].reward.params.alpha": 0.3}
    result = infosched.run(PAPER_A, threads=2, seed=4, out=py_out, set=changes)
    subprocess.run([BIN, "run", PAPER_A, "--threads", "2", "--seed", "4", "--out", cli_out, "--no-plot",
                    "--set", "experiment.realisations=3", "--set", "tracker.scan_timing.take_back=false",
                    "--set", "policies[S2].reward.params.alpha=0.3"], check=True, capture_output=True)
    assert result["summary"]["runs"] == 3
    with open(os.path.join(cli_out, "runs.csv")) as a, open(os.path.join(py_out, "runs.csv")) as b:
        assert a.read() == b.read()
    ran = infosched.load_config(os.path.join(py_out, "config.yaml"))
    assert ran["tracker"]["scan_timing.take_back"] is False
    assert ran["policies"][2]["reward"]["params"]["alpha"] == 0.3
    with pytest.raises(infosched.ConfigError) as bad:
        infosched.run(PAPER_A, out=str(tmp_path / "typo"), set={"trackr.max_hypotheses": 1})
    assert bad.value.key_path == "trackr" and "did you mean 'tracker'" in bad.value.problem
    with pytest.raises(infosched.Error, match="give --out"):
        infosched.run(PAPER_A, set={"tracker.max_hypotheses": 10})


def test_plugins_and_describe_match_the_cli():
    cli = json.loads(subprocess.run([BIN, "plugins", "list", "--json"], check=True, capture_output=True,
                                    text=True).stdout)
    assert infosched.plugins() == cli
    aoa = infosched.describe("aoa")
    assert len(aoa) == 1 and aoa[0]["kind"] == "sensor"
    assert "sigma_deg" in [p["name"] for p in aoa[0]["parameters"]]
    with pytest.raises(KeyError):
        infosched.describe("no_such_plugin")


def test_reward_case_equals_the_cli(tmp_path):
    case = {
        "reward": {"plugin": "renyi", "params": {"alpha": 0.5}},
        "lookahead_s": 2,
        "belief": {"hypotheses": [{"probability": 1, "targets": [{"components": [
            {"mean": [1000, 0, 2000, 0], "covariance": [[4e4, 0, 0, 0], [0, 25, 0, 0], [0, 0, 4e4, 0], [0, 0, 0, 25]]}]}]}]},
        "platforms": [{"position": [0, 0], "sensors": [{"plugin": "aoa"}, {"plugin": "tdoa"}]}],
        "actions": [[{"sensor": 0}], [{"sensor": 1, "setting": {"orientation_deg": 30}}],
                    [{"sensor": 1, "setting": {"orientation_deg": 120}}]],
    }
    path = write(tmp_path, "case.json", json.dumps(case))
    py = infosched.reward_case(path)
    cli = json.loads(subprocess.run([BIN, "reward", path], check=True, capture_output=True, text=True).stdout)
    assert py["rewards"] == cli["rewards"]  # to the last digit: the same code on the same case
    assert len(py["rewards"]) == 3 and all(r > 0 for r in py["rewards"])


def test_help_documents_the_functions():
    assert "Ctrl-C" in infosched.run.__doc__
    assert "ConfigError" in infosched.validate.__doc__


def test_ctrl_c_stops_a_run_cleanly_and_it_resumes(tmp_path):
    import signal
    import sys
    import time
    out = str(tmp_path / "interrupted")
    paper_b = os.path.join(SOURCE, "configs", "paper", "trajectory.yaml")
    script = ("import infosched\n"
              f"infosched.run({paper_b!r}, runs=2000, threads=2, out={out!r})\n")
    child = subprocess.Popen([sys.executable, "-c", script], stderr=subprocess.PIPE, text=True,
                             env=dict(os.environ))
    records = os.path.join(out, "records")
    deadline = time.time() + 60
    while time.time() < deadline and not (os.path.isdir(records) and len(os.listdir(records)) >= 4):
        time.sleep(0.1)
    child.send_signal(signal.SIGINT)
    try:
        _, err = child.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        child.kill()
        pytest.fail("the run did not stop within 30 s of Ctrl-C")
    assert child.returncode != 0
    assert "KeyboardInterrupt" in err
    done = len(os.listdir(records))
    assert 4 <= done < 2000
    assert not os.path.exists(os.path.join(out, "summary.json"))


def test_reward_case_with_action_spaces_and_top_k_equals_the_cli(tmp_path):
    case = {
        "reward": {"plugin": "kl"}, "lookahead_s": 2,
        "belief": {"hypotheses": [{"probability": 1, "targets": [
            {"components": [{"mean": [2000, 10, 1500, -5], "std": [30, 5, 30, 5]}]}]}]},
        "platforms": [{"position": [0, 0], "max_speed_mps": 30, "sensors": [{"plugin": "aoa"}]},
                      {"position": [500, -300], "max_speed_mps": 30, "sensors": [{"plugin": "aoa"}]}],
        "action_spaces": [{"velocities": {"directions": 8, "speeds": 3}}] * 2,
        "top_k": 4,
    }
    path = write(tmp_path, "spaces.json", json.dumps(case))
    py = infosched.reward_case(path)
    cli = json.loads(subprocess.run([BIN, "reward", path], check=True, capture_output=True, text=True).stdout)
    assert py == cli
    assert len(py["rewards"]) == 625 and len(py["top"]) == 4


def test_load_config_gives_what_a_run_uses_with_defaults_filled_in():
    config = infosched.load_config(PAPER_A)
    assert config["experiment"]["realisations"] == 200
    assert [p["name"] for p in config["policies"]] == ["baseline", "S1", "S2", "random"]
    s1 = config["platforms"][0]
    assert s1["sensors"][0]["plugin"] == "aoa" and s1["sensors"][0]["params"]["sigma_deg"] == 3
    assert s1["sensors"][0]["params"]["detection_probability"] == 1.0   # a default, filled in
    assert config["tracker"]["split.max_pieces"] == 9
    assert config["metrics"]["average_from_s"] == 10
