# Stress case: a target that appears far from where the platforms are. Two
# emitters are tracked from the start near the two controlled platforms; T3
# switches on at 20 s about 6 km away, where P_D has fallen to a quarter
# (P_D halves at 4 km), so it is found sooner by a platform that goes looking.
# A static and a scripted receiver measure too. P_D 0.9 at short range and
# 0.1 false alarms per second on every receiver. Policies: random, Renyi and
# KL with coordinate search in each reward's default mode, Renyi separable.
description: "Stress: a target appearing far from the platforms, range-dependent P_D, clutter"
experiment:
  name: stress_far_appearance
  realisations: 100
  seed: 13
  threads: 2
scenario:
  duration_s: 100
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [1200, 10, 900, 5]
      process_noise_q: 0.25
    - name: T2
      initial_state: [300, 5, 2200, -8]
      process_noise_q: 0.25
      scan_period_s: 3
    - name: T3                      # appears far away
      initial_state: [6200, -15, 5600, -10]
      process_noise_q: 0.25
      appear_s: 20
      scan_period_s: 2.5
tracker:
  process_noise_q: 0.25
  birth:
    components: 16
    min_range_m: 100
    max_range_m: 12000
    velocity_std_mps: 30
    rate_hz: 0.005
  max_hypotheses: 20
  hypothesis_ratio: 0.001
metrics:
  time_step_s: 1
  ospa_cutoff_m: 500
  ospa_order: 2
  average_from_s: 20
  windows:
    - {name: after_30s, from_s: 30, to_s: 100}
    - {name: appearing, from_s: 20, to_s: 50}
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 500], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
  - name: C2
    motion: {type: controlled, position: [800, 1800], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
  - name: S3
    motion: {type: static, position: [2000, 0]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 3000], [3000, 3000]], speed_mps: 30}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
policies:
  - name: random
    search: {plugin: random}
    actions: &actions
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5}}
    search: {plugin: coordinate}
    actions: *actions
  - name: kl
    reward: {plugin: kl}
    search: {plugin: coordinate}
    actions: *actions
  - name: renyi_separable
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    actions: *actions
