# Stress case: two targets whose paths cross at (2000, 2000) at t = 40 s,
# seen by two velocity-controlled AOA platforms and one static one, with
# P_D 0.9 and 0.2 false alarms per second per receiver. The tracks must keep
# their identities (label switches) and the number of targets through the
# crossing. The controlled platforms are free to close in on the targets.
description: "Stress: two crossing targets with clutter"
experiment:
  name: stress_crossing
  realisations: 100
  seed: 11
  threads: 2
scenario:
  duration_s: 80
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [400, 40, 2000, 0]
      process_noise_q: 0.1
    - name: T2
      initial_state: [2000, 0, 400, 40]
      process_noise_q: 0.1
tracker:
  process_noise_q: 0.1
  birth:
    components: 12
    min_range_m: 100
    max_range_m: 6000
    velocity_std_mps: 40
    rate_hz: 0.005
  max_hypotheses: 20
  hypothesis_ratio: 0.001
metrics:
  time_step_s: 1
  ospa_cutoff_m: 500
  ospa_order: 2
  average_from_s: 20
  windows:
    - {name: crossing, from_s: 30, to_s: 50}
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 3500], max_speed_mps: 80}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.2
  - name: C2
    motion: {type: controlled, position: [3500, 500], max_speed_mps: 80}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.2
  - name: S3
    motion: {type: static, position: [3500, 3500]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.2
policies:
  - name: random
    search: {plugin: random}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: nlopt
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: nlopt, params: {algorithm: LN_BOBYQA, max_evaluations: 20}}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 3, continuous: true}}
