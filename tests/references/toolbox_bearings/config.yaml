# The bearings-only tracking demo of the EKF/UKF toolbox (Hartikainen, Solin &
# Sarkka, "Optimal filtering with Kalman filters and smoothers", 2011,
# section 3.3): one target, two static bearing sensors a few units from it,
# bearings every 0.01 s. `generate.py` writes the toolbox's own data for it;
# `infosched track` replays them. Units are the demo's (unit-free), read as
# metres and seconds.
description: "Reference: EKF/UKF toolbox bearings-only demo (two static AOA sensors, dt 0.01)"
experiment:
  name: toolbox_bearings
  realisations: 1
  seed: 1
scenario:
  duration_s: 5                 # 500 steps of 0.01 s
  targets:
    - name: T1                  # the demo's start; its turns are in generate.py
      initial_state: [0, 1, 0, 0]
tracker:
  process_noise_q: 0.1          # the demo's q (lti_disc of white acceleration)
  birth: {rate_hz: 0}           # the demo's filter knows there is one target
  death_after_s: 100
  initial_tracks:               # the demo's prior: mean 0, diag(0.1, 10, 0.1, 10)
    - mean: [0, 0, 0, 0]
      covariance: [[0.1, 0, 0, 0], [0, 10, 0, 0], [0, 0, 0.1, 0], [0, 0, 0, 10]]
metrics:
  time_step_s: 0.01             # an estimate after every step, as the demo scores
  ospa_cutoff_m: 10
platforms:
  - name: S1
    motion: {type: static, position: [-1, -2]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2.8647889756541161}   # 0.05 rad
        arrival: {type: fixed_rate, period_s: 0.01, phase_s: 0.01}
  - name: S2
    motion: {type: static, position: [1, 1]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2.8647889756541161}
        arrival: {type: fixed_rate, period_s: 0.01, phase_s: 0.01}
policies:
  - name: both
    search: {plugin: fixed}
