# The single-observer bearings-only problem (Ristic, Arulampalam and Gordon,
# "Beyond the Kalman Filter", ch. 6): one velocity-controlled observer with a
# bearings (AOA, 1 deg) receiver and one constant-velocity target about 4 km
# away. From one place bearings say nothing of range; the observer must
# manoeuvre across the line of sight to make it observable, and the gain of a
# manoeuvre shows only some steps later. A myopic policy (h = 1: the expected
# Renyi divergence of the next bearing alone) favours closing in along the
# line of sight, which makes each bearing sharper but leaves range unobserved.
#
# The target is known to exist from t = 0: the prior is a range-parameterised
# mixture along the first bearing (8 components, ranges 1.5-9 km on a geometric
# grid, 1 deg across, velocity std 10 m/s), with birth off. Every policy keeps
# 500 m from the estimated target. The policies differ only in the horizon h
# of the planner (search plugin `horizon`, steps of T = 2 s), each from the
# grid's best action, the previous plan and 3 random plans (the problem has
# several local optima: from the myopic start alone L-BFGS stays in the
# myopic basin); h1 is the reference of the paired comparisons. Run by `scripts/study.py run horizon`.
description: "Single observer, bearings only: looking ahead h = 1, 3, 5, 8 steps"
experiment:
  name: single_observer
  realisations: 200
  seed: 1
  threads: 2
scenario:
  duration_s: 120
  scan_period_s: 2
  targets:
    - name: T
      initial_state: [2000, -6, 3464.1, -3]
      process_noise_q: 0.01
tracker:
  process_noise_q: 0.01
  birth: {rate_hz: 0}
  initial_tracks:
    - components:
        - weight: 0.125000
          mean: [838.9, 0, 1453.0, 0]
          covariance: [[8958.0, 0, 14030.5, 0], [0, 100, 0, 0], [14030.5, 0, 25159.0, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [1049.5, 0, 1817.7, 0]
          covariance: [[14020.0, 0, 21958.9, 0], [0, 100, 0, 0], [21958.9, 0, 39375.9, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [1312.9, 0, 2274.0, 0]
          covariance: [[21942.4, 0, 34367.6, 0], [0, 100, 0, 0], [34367.6, 0, 61626.7, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [1642.5, 0, 2844.9, 0]
          covariance: [[34341.8, 0, 53788.2, 0], [0, 100, 0, 0], [53788.2, 0, 96451.0, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [2054.8, 0, 3559.0, 0]
          covariance: [[53747.8, 0, 84183.0, 0], [0, 100, 0, 0], [84183.0, 0, 150953.9, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [2570.6, 0, 4452.5, 0]
          covariance: [[84119.8, 0, 131753.5, 0], [0, 100, 0, 0], [131753.5, 0, 236255.7, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [3215.9, 0, 5570.2, 0]
          covariance: [[131654.6, 0, 206205.4, 0], [0, 100, 0, 0], [206205.4, 0, 369760.1, 0], [0, 0, 0, 100]]
        - weight: 0.125000
          mean: [4023.3, 0, 6968.5, 0]
          covariance: [[206050.5, 0, 322728.9, 0], [0, 100, 0, 0], [322728.9, 0, 578705.8, 0], [0, 0, 0, 100]]
metrics:
  time_step_s: 2
  ospa_cutoff_m: 2000
  ospa_order: 2
  average_from_s: 0
  windows:
    - {name: first_minute, from_s: 0, to_s: 60}
    - {name: second_minute, from_s: 60, to_s: 120}
platforms:
  - name: observer
    motion: {type: controlled, position: [0, 0], max_speed_mps: 25}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
policies:
  - name: h1
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: horizon, params: {steps: 1, random_starts: 3}}
    lookahead_s: 2
    stand_off_m: 500
    actions:
      - {platform: observer, velocities: {directions: 8, speeds: 2, continuous: true}}
  - name: h3
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: horizon, params: {steps: 3, random_starts: 3}}
    lookahead_s: 2
    stand_off_m: 500
    actions:
      - {platform: observer, velocities: {directions: 8, speeds: 2, continuous: true}}
  - name: h5
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: horizon, params: {steps: 5, random_starts: 3}}
    lookahead_s: 2
    stand_off_m: 500
    actions:
      - {platform: observer, velocities: {directions: 8, speeds: 2, continuous: true}}
  - name: h8
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: horizon, params: {steps: 8, random_starts: 3}}
    lookahead_s: 2
    stand_off_m: 500
    actions:
      - {platform: observer, velocities: {directions: 8, speeds: 2, continuous: true}}
