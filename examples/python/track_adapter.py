#!/usr/bin/python3
"""How code that holds its tracks as means and covariances (as Stone Soup
does: a GaussianState per track, state vector [x, vx, y, vy]) asks infosched
which way to move its sensors. Plain numpy; the Track class stands in for the
caller's own track type.

    PYTHONPATH=build/default/python /usr/bin/python3 examples/python/track_adapter.py
"""
from dataclasses import dataclass

import numpy as np

import infosched


@dataclass
class Track:  # the caller's track: a Gaussian state
    mean: np.ndarray        # [x, vx, y, vy]
    covariance: np.ndarray  # 4 x 4
    existence: float = 1.0


def belief_from_tracks(tracks):
    """One hypothesis, one Gaussian component per track."""
    return infosched.Belief(weights=np.ones(len(tracks)), means=np.stack([t.mean for t in tracks]),
                            covariances=np.stack([t.covariance for t in tracks]),
                            target=np.arange(len(tracks)), existence=np.array([t.existence for t in tracks]))


def velocity_choices(max_speed, headings=8, speeds=(0.5, 1.0)):
    """Standing still and `headings` directions at each fraction of max_speed."""
    moves = [[0.0, 0.0]] + [[s * max_speed * np.cos(h), s * max_speed * np.sin(h)]
                            for h in 2 * np.pi * np.arange(headings) / headings for s in speeds]
    return np.array(moves)


def choose_velocities(tracks, sensor_positions, max_speed=30.0, lookahead_s=2.0, process_noise=1.0):
    """The joint move of the bearings platforms that maximises the expected KL
    divergence (mutual information) of their next measurements."""
    platforms = [infosched.Platform(p, [infosched.Sensor("aoa", sigma_deg=2)]) for p in sensor_positions]
    moves = velocity_choices(max_speed)
    spaces = [{"sensor": np.zeros(len(moves), dtype=int), "velocity": moves} for _ in platforms]
    top = infosched.best(infosched.Reward("kl"), belief_from_tracks(tracks), platforms, spaces, k=3,
                         lookahead_s=lookahead_s, process_noise=process_noise)
    return [[moves[i] for i in choice] for choice in top["choice"]], top["rewards"], top["evaluated"]


if __name__ == "__main__":
    tracks = [Track(np.array([2000.0, 10, 1500, -5]), np.diag([900.0, 25, 900, 25])),
              Track(np.array([-1200.0, 0, 2500, 8]), np.diag([2500.0, 25, 400, 25]), existence=0.8)]
    choices, rewards, evaluated = choose_velocities(tracks, [[0, 0], [500, -300]])
    print(f"scored {evaluated} joint moves; the best three:")
    for moves, reward in zip(choices, rewards):
        print("  " + ", ".join(f"platform {j}: v = ({v[0]:6.1f}, {v[1]:6.1f}) m/s" for j, v in enumerate(moves))
              + f"   expected KL {reward:.4f}")
