#!/usr/bin/python3
"""Through Python, the cost per joint configuration of scoring one decision:
two moving bearings platforms with 25 moves each (8 headings x 3 speeds and
standing still), two tracks, expected KL: 625 joint configurations in one
call of infosched.best (and of infosched.rewards with the product given).
Prints the median over repeated calls, in microseconds per configuration.

    PYTHONPATH=build/default/python /usr/bin/python3 bench/python_rewards.py
"""
import statistics
import time

import numpy as np

import infosched

COV = np.diag([900.0, 25.0, 900.0, 25.0])
belief = infosched.Belief(np.ones(2), np.array([[2000.0, 10, 1500, -5], [-1200.0, 0, 2500, 8]]),
                          np.stack([COV, COV]), target=np.array([0, 1]))
platforms = [infosched.Platform([0, 0], [infosched.Sensor("aoa", sigma_deg=2)]),
             infosched.Platform([500, -300], [infosched.Sensor("aoa", sigma_deg=2)])]
moves = [[0.0, 0.0]] + [[s * np.cos(h), s * np.sin(h)] for h in np.arange(8) * np.pi / 4 for s in (10, 20, 30)]
velocity = np.array(moves)
spaces = [{"sensor": np.zeros(len(moves), dtype=int), "velocity": velocity} for _ in platforms]
n = len(moves) ** 2
sensor = np.zeros((n, 2), dtype=int)
joint_velocity = np.stack([np.repeat(velocity, len(moves), axis=0), np.tile(velocity, (len(moves), 1))], axis=1)
reward = infosched.Reward("kl")


def per_configuration_us(call, repeats=200):
    call()  # warm up
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        samples.append((time.perf_counter() - start) / n * 1e6)
    return statistics.median(samples)


best = per_configuration_us(lambda: infosched.best(reward, belief, platforms, spaces, k=5, lookahead_s=2))
rewards = per_configuration_us(
    lambda: infosched.rewards(reward, belief, platforms, sensor, joint_velocity, lookahead_s=2))
print(f"{n} joint configurations per call, median of 200 calls:")
print(f"  infosched.best (product built in C++, top 5): {best:.3f} us per configuration")
print(f"  infosched.rewards (joint actions as arrays):  {rewards:.3f} us per configuration")
