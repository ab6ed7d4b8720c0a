#!/usr/bin/python3
"""Closing the loop from Python: a simulated UAV flies where infosched tells
it. Two emitters sweep their beams; the UAV and a ground station hear each
when its beam passes them and measure a bearing. Each bearing and the UAV's
telemetry go to an infosched.Scheduler, which decides the UAV's next
velocity; the UAV flies it until the next bearing. Plain Python besides the
Scheduler; the world here is the example's own, not infosched's simulator.

    PYTHONPATH=build/default/python /usr/bin/python3 examples/python/closed_loop.py
"""
import math
import os
import random
import statistics
import tempfile

import infosched

CONFIG = """
description: "Example: a UAV and a ground station, both bearings, scheduled from Python"
experiment: {name: closed_loop_example, seed: 1}
scenario:
  duration_s: 60
  scan_period_s: 2
  targets:   # not used by the Scheduler: the example simulates its own world
    - {name: T1, initial_state: [1500, 10, 2500, -5]}
platforms:
  - name: uav
    motion: {type: controlled, position: [0, 0], max_speed_mps: 50}
    sensors: [{plugin: aoa, params: {sigma_deg: 1}}]
  - name: station
    motion: {type: static, position: [3000, 3000]}
    sensors: [{plugin: aoa, params: {sigma_deg: 1}}]
policies:
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5}}
    search: {plugin: coordinate}
    actions:
      - {platform: uav, velocities: {directions: 8, speeds: 2}}
"""

SIGMA = math.radians(1.0)
PERIOD = 2.0
EMITTERS = [  # x, vx, y, vy, beam phase (rad)
    [1500.0, 10.0, 2500.0, -5.0, 0.4],
    [3000.0, -8.0, 1000.0, 6.0, 2.1],
]
STATION = (3000.0, 3000.0)


def emitter_at(e, t):
    return e[0] + e[1] * t, e[2] + e[3] * t


def pulse_times(e, receiver_at, until):
    """When emitter e's beam points at the receiver (a few fixed-point steps:
    the line to the receiver turns slowly as both move)."""
    rate = 2.0 * math.pi / PERIOD
    times, k = [], 0
    while True:
        t = k * PERIOD
        for _ in range(4):
            x, y = emitter_at(e, t)
            rx, ry = receiver_at(t)
            direction = math.atan2(ry - y, rx - x)
            t = k * PERIOD + ((direction - e[4]) % (2.0 * math.pi)) / rate
        if t > until:
            return times
        times.append(t)
        k += 1


def main():
    rng = random.Random(3)
    path = os.path.join(tempfile.mkdtemp(), "closed_loop.yaml")
    with open(path, "w") as f:
        f.write(CONFIG)
    scheduler = infosched.Scheduler(path, policy="renyi")
    uav, now = [0.0, 0.0], 0.0
    first = scheduler.decide(0.0)
    latencies, velocity = [first["latency_us"]], first["actions"][0]["velocity"]
    # The station's pulses are known in advance; the UAV's depend on where it
    # flies, so each next one is found from where it is heading.
    station = [(t, i) for i, e in enumerate(EMITTERS) for t in pulse_times(e, lambda t: STATION, 60.0)]
    heard = {i: now for i in range(len(EMITTERS))}
    while now < 60.0:
        # The UAV's next pulse of each emitter, were it to keep its velocity.
        def uav_at(t, start=list(uav), v=list(velocity), t0=now):
            return start[0] + v[0] * (t - t0), start[1] + v[1] * (t - t0)
        candidates = []
        for i, e in enumerate(EMITTERS):
            later = [t for t in pulse_times(e, uav_at, 62.0) if t > now and t > heard[i] + 0.25 * PERIOD]
            if later:
                candidates.append((later[0], i, "uav"))
        candidates += [(t, i, "station") for t, i in station if t > now]
        t, i, who = min(candidates)
        if t > 60.0:
            break
        uav = list(uav_at(t))
        now = t
        if who == "uav":
            heard[i] = t
        rx, ry = uav if who == "uav" else STATION
        x, y = emitter_at(EMITTERS[i], t)
        bearing = math.atan2(y - ry, x - rx) + rng.gauss(0.0, SIGMA)
        bearing = math.atan2(math.sin(bearing), math.cos(bearing))
        scheduler.platform(t, "uav", position=uav, velocity=velocity)
        scheduler.measurement(t, who, "aoa", value=[bearing])
        decision = scheduler.decide(t)
        latencies.append(decision["latency_us"])
        velocity = decision["actions"][0]["velocity"]
    tracks = scheduler.tracks(now)
    errors = []
    for e in EMITTERS:
        x, y = emitter_at(e, now)
        errors.append(min(math.hypot(tr["mean"][0] - x, tr["mean"][2] - y) for tr in tracks))
    print(f"{len(latencies)} decisions, median {statistics.median(latencies):.0f} us; UAV ends at "
          f"({uav[0]:.0f}, {uav[1]:.0f}) m")
    print(f"{len(tracks)} tracks; each emitter's nearest at " + ", ".join(f"{d:.0f} m" for d in errors))


if __name__ == "__main__":
    main()
