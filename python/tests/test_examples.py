"""The examples under examples/python run as documented."""
import os
import subprocess
import sys

SOURCE = os.environ["INFOSCHED_SOURCE_DIR"]


def run_example(name, cwd):
    return subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", name)], cwd=cwd,
                          capture_output=True, text=True, check=True, env=dict(os.environ, MPLBACKEND="Agg")).stdout


def test_the_orientation_example_plots_and_finds_a_tdoa_orientation_better_than_aoa(tmp_path):
    out = run_example("tdoa_orientation.py", tmp_path)
    assert (tmp_path / "tdoa_orientation.png").exists()
    assert "TDOA best at" in out


def test_the_track_adapter_scores_every_joint_move(tmp_path):
    out = run_example("track_adapter.py", tmp_path)
    assert "scored 289 joint moves" in out


def test_the_closed_loop_example_tracks_both_emitters_from_the_uav_it_steers(tmp_path):
    out = run_example("closed_loop.py", tmp_path)
    assert "2 tracks" in out
    # Two bearing receivers and a minute of scans: tens of metres, against
    # hundreds for a track on the wrong crossing.
    distances = [float(d.split()[0]) for d in out.split("nearest at ")[1].split(", ")]
    assert max(distances) < 100.0
