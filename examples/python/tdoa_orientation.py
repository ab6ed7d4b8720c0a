#!/usr/bin/python3
"""Paper experiment A's decision on one belief: the expected Renyi
divergence (alpha = 0.5) of platform S1's choices, the AOA receiver and the
TDOA receiver at each baseline orientation, for a target at [500, 3500] with
a 300 m position spread. Plots the reward against the TDOA orientation with
the AOA reward as a line (tdoa_orientation.png).

    PYTHONPATH=build/default/python /usr/bin/python3 examples/python/tdoa_orientation.py
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import infosched

# The belief: one target, one Gaussian component.
belief = infosched.Belief(weights=np.ones(1), means=np.array([[500.0, 50, 3500, -40]]),
                          covariances=np.diag([300.0**2, 20.0**2, 300.0**2, 20.0**2])[None])
# Platform S1 of configs/paper/type_orientation.yaml: sensor 0 is AOA, 1 is TDOA.
s1 = infosched.Platform([1000, 1000], [infosched.Sensor("aoa", sigma_deg=3),
                                       infosched.Sensor("tdoa", sigma_ns=6, r_m=50)])
reward = infosched.Reward("renyi", alpha=0.5)

orientations = np.linspace(0, 180, 181)
tdoa = infosched.rewards(reward, belief, [s1], sensor=np.ones((len(orientations), 1), dtype=int),
                         settings=orientations.reshape(-1, 1, 1))
aoa = infosched.rewards(reward, belief, [s1], sensor=np.zeros((1, 1), dtype=int))[0]
best = orientations[np.argmax(tdoa)]
print(f"AOA: {aoa:.4f}; TDOA best at {best:.0f} deg: {tdoa.max():.4f}, worst {tdoa.min():.4f}")

plt.plot(orientations, tdoa, label="TDOA at orientation")
plt.axhline(aoa, color="k", linestyle="--", label="AOA")
plt.xlabel("TDOA baseline orientation (deg)")
plt.ylabel("expected Renyi divergence (alpha = 0.5)")
plt.legend()
plt.savefig("tdoa_orientation.png", dpi=120)
print("plot in tdoa_orientation.png")
