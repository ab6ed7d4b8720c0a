"""Rewards from numpy arrays: equal to `infosched reward` on the same case,
top-k in order, and bad arrays refused with a clear message."""
import json
import os
import subprocess

import numpy as np
import pytest

import infosched

BIN = os.environ["INFOSCHED_BIN"]

COV = np.diag([900.0, 25.0, 900.0, 25.0])


def two_target_case():
    """Two tracks, two bearings platforms with velocity actions: as a reward
    case for the CLI and as module objects."""
    means = np.array([[2000.0, 10, 1500, -5], [-1200.0, 0, 2500, 8]])
    velocities = [[0, 0], [30, 0], [0, 30], [-30, 0], [0, -30]]
    case = {
        "reward": {"plugin": "kl"},
        "lookahead_s": 2,
        "process_noise": 1,
        "belief": {"hypotheses": [{"probability": 1, "targets": [
            {"components": [{"weight": 1, "mean": m.tolist(), "covariance": COV.tolist()}]} for m in means]}]},
        "platforms": [{"position": [0, 0], "sensors": [{"plugin": "aoa", "params": {"sigma_deg": 2}}]},
                      {"position": [500, -300], "sensors": [{"plugin": "aoa", "params": {"sigma_deg": 2}}]}],
        "actions": [[{"velocity": a}, {"velocity": b}] for a in velocities for b in velocities],
    }
    belief = infosched.Belief(np.ones(2), means, np.stack([COV, COV]), target=np.array([0, 1]))
    platforms = [infosched.Platform([0, 0], [infosched.Sensor("aoa", sigma_deg=2)]),
                 infosched.Platform([500, -300], [infosched.Sensor("aoa", sigma_deg=2)])]
    return case, belief, platforms, np.array(velocities, dtype=float)


def test_rewards_equal_the_clis_to_the_last_digit(tmp_path):
    case, belief, platforms, v = two_target_case()
    path = tmp_path / "case.json"
    path.write_text(json.dumps(case))
    cli = json.loads(subprocess.run([BIN, "reward", str(path)], check=True, capture_output=True, text=True).stdout)
    n = len(v)
    sensor = np.zeros((n * n, 2), dtype=int)
    velocity = np.stack([np.repeat(v, n, axis=0), np.tile(v, (n, 1))], axis=1)
    py = infosched.rewards(infosched.Reward("kl"), belief, platforms, sensor, velocity, lookahead_s=2, process_noise=1)
    assert py.tolist() == cli["rewards"]  # the same doubles, not merely close
    assert infosched.reward_case(str(path))["rewards"] == cli["rewards"]


def test_best_returns_the_top_k_in_order_of_the_product():
    _, belief, platforms, v = two_target_case()
    spaces = [{"sensor": np.zeros(len(v), dtype=int), "velocity": v} for _ in platforms]
    reward = infosched.Reward("kl")
    top = infosched.best(reward, belief, platforms, spaces, k=4, lookahead_s=2, process_noise=1)
    n = len(v)
    sensor = np.zeros((n * n, 2), dtype=int)
    velocity = np.stack([np.repeat(v, n, axis=0), np.tile(v, (n, 1))], axis=1)
    all_rewards = infosched.rewards(reward, belief, platforms, sensor, velocity, lookahead_s=2, process_noise=1)
    order = sorted(range(n * n), key=lambda i: (-all_rewards[i], i))[:4]
    assert top["joint_index"].tolist() == order
    assert top["rewards"].tolist() == [all_rewards[i] for i in order]
    assert top["choice"].tolist() == [[i // n, i % n] for i in order]
    assert top["evaluated"] == n * n
    assert all(a >= b for a, b in zip(top["rewards"], top["rewards"][1:]))


def test_a_platform_that_takes_no_measurement_adds_nothing():
    _, belief, platforms, _ = two_target_case()
    reward = infosched.Reward("renyi", alpha=0.5)
    both = infosched.rewards(reward, belief, platforms, np.array([[0, -1]]))
    alone = infosched.rewards(reward, belief, platforms[:1], np.array([[0]]))
    assert both.tolist() == alone.tolist()


def bad_belief(**changes):
    args = dict(weights=np.ones(1), means=np.array([[0.0, 0, 1000, 0]]), covariances=COV[None].copy())
    args.update(changes)
    return infosched.Belief(**args)


@pytest.mark.parametrize("changes, message", [
    (dict(means=np.zeros((1, 3))), "means must have shape (n, 4)"),
    (dict(weights=np.ones(2)), "weights must have shape (n,)"),
    (dict(covariances=np.zeros((1, 3, 3))), "covariances must have shape (n, 4, 4)"),
    (dict(covariances=(COV + 5 * np.triu(np.ones((4, 4)), 1))[None]), "not symmetric"),
    (dict(covariances=-COV[None]), "not positive definite"),
    (dict(means=np.array([[np.nan, 0, 0, 0]])), "NaN"),
    (dict(weights=np.array([0.5])), "must sum to 1"),
    (dict(hypothesis=np.array([1])), "hypothesis_probabilities"),
])
def test_bad_arrays_give_a_clear_error(changes, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        bad_belief(**changes)


def test_bad_actions_and_parameters_give_a_clear_error():
    _, belief, platforms, _ = two_target_case()
    reward = infosched.Reward("kl")
    with pytest.raises(ValueError, match="sensor must have shape"):
        infosched.rewards(reward, belief, platforms, np.zeros((3, 1), dtype=int))
    with pytest.raises(ValueError, match="has no sensor 2"):
        infosched.rewards(reward, belief, platforms, np.array([[0, 2]]))
    with pytest.raises(infosched.Error, match="unknown parameter 'sigma'"):
        infosched.Sensor("aoa", sigma=3)
    with pytest.raises(infosched.Error, match="sigma_deg"):
        infosched.Sensor("aoa", sigma_deg=-1)
    with pytest.raises(infosched.Error, match="did you mean"):
        infosched.Reward("renyii")


def test_a_search_plugin_chooses_as_in_a_run():
    _, belief, platforms, v = two_target_case()
    reward = infosched.Reward("kl")
    spaces = [{"velocities": v} for _ in platforms]
    exhaustive = infosched.search(infosched.Search("joint"), reward, belief, platforms, spaces, lookahead_s=2,
                                  process_noise=1)
    top = infosched.best(reward, belief, platforms, [{"sensor": np.zeros(len(v), dtype=int), "velocity": v}] * 2,
                         k=1, lookahead_s=2, process_noise=1)
    # The search scores through the run's objective (a separable reward's
    # terms summed per platform), the same value to rounding.
    assert exhaustive["reward"] == pytest.approx(top["rewards"][0], rel=1e-12)
    chosen = [a["velocity"] for a in exhaustive["actions"]]
    assert chosen == [v[i].tolist() for i in top["choice"][0]]
    # A coordinate search is no better than the exhaustive one, and what it
    # reports is the reward of what it chose.
    coordinate = infosched.search(infosched.Search("coordinate"), reward, belief, platforms, spaces,
                                  lookahead_s=2, process_noise=1)
    assert coordinate["reward"] <= exhaustive["reward"]
    velocity = np.array([[a["velocity"] for a in coordinate["actions"]]])
    again = infosched.rewards(reward, belief, platforms, np.zeros((1, 2), dtype=int), velocity, lookahead_s=2,
                              process_noise=1)
    assert again[0] == pytest.approx(coordinate["reward"], rel=1e-12)
    # A continuous search may leave the grid, inside the speed limit.
    nlopt = infosched.search(infosched.Search("nlopt"), reward, belief, platforms,
                             [{"velocities": v, "max_speed_mps": 30.0}] * 2, lookahead_s=2, process_noise=1)
    assert all(np.hypot(*a["velocity"]) <= 30.0 + 1e-9 for a in nlopt["actions"])
    assert nlopt["reward"] > 0


def test_a_bad_search_space_gives_a_clear_error():
    _, belief, platforms, v = two_target_case()
    reward, search = infosched.Reward("kl"), infosched.Search("coordinate")
    with pytest.raises(ValueError, match="action space 1: no sensor 3"):
        infosched.search(search, reward, belief, platforms, [{}, {"sensors": [3]}])
    with pytest.raises(ValueError, match="has 0 settings, got 1 values"):
        infosched.search(search, reward, belief, platforms, [{"settings": {0: [[5.0]]}}, {}])
    with pytest.raises(ValueError, match="velocities must have shape"):
        infosched.search(search, reward, belief, platforms, [{"velocities": np.zeros((2, 3))}, {}])
    with pytest.raises(ValueError, match="one action space per platform"):
        infosched.search(search, reward, belief, platforms, [{}])
