# The stress suite's mixed scenario (births, deaths, clutter at 0.1 per
# second per receiver, P_D 0.9, a static platform choosing AOA or TDOA) where
# the two controlled platforms also carry a range-rate receiver and measure
# with one of their two per scan. Policies: the Renyi divergence of the whole
# state and of the position marginal. Everything else is configs/stress/mixed.yaml.
# Stress case: a new user's own scenario. Three emitters with
# their own scan periods (T2 appears at 25 s, T3 disappears at 60 s), four
# platforms of mixed kinds (two velocity-controlled AOA, one static AOA/TDOA,
# one scripted AOA), P_D 0.9 and 0.1 false alarms per second per receiver.
# Policies: random, Renyi and KL with coordinate search, Renyi with joint search.
description: "Stress: mixed platforms, targets that come and go, clutter"
experiment:
  name: marginal_mixed_range_rate
  realisations: 100
  seed: 7
  threads: 2
scenario:
  duration_s: 90
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [600, 25, 3200, -8]
      process_noise_q: 0.25
    - name: T2                      # appears mid-run
      initial_state: [3600, -20, 1200, 12]
      process_noise_q: 0.25
      appear_s: 25
      scan_period_s: 3
    - name: T3                      # disappears mid-run
      initial_state: [2200, 4, 400, 28]
      process_noise_q: 0.25
      disappear_s: 60
      scan_period_s: 2.5
tracker:
  process_noise_q: 0.25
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
    - {name: after_30s, from_s: 30, to_s: 90}
platforms:
  - name: C1
    motion: {type: controlled, position: [400, 400], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
      - plugin: range_rate
        params: {sigma_mps: 0.5, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
  - name: C2
    motion: {type: controlled, position: [3600, 3600], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
      - plugin: range_rate
        params: {sigma_mps: 0.5, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
  - name: S3
    motion: {type: static, position: [2000, 2000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 4200], [4200, 4200]], speed_mps: 40}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
policies:
  - name: state             # Renyi of the whole state (paired reference)
    reward: {plugin: renyi, params: {alpha: 0.5, marginal: state, mode: separable}}
    search: {plugin: coordinate}
    actions:
      - {platform: C1, sensors: [aoa, range_rate], velocities: {directions: 8, speeds: 2}}
      - {platform: C2, sensors: [aoa, range_rate], velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: position          # Renyi of the position marginal only
    reward: {plugin: renyi, params: {alpha: 0.5, marginal: position, mode: separable}}
    search: {plugin: coordinate}
    actions:
      - {platform: C1, sensors: [aoa, range_rate], velocities: {directions: 8, speeds: 2}}
      - {platform: C2, sensors: [aoa, range_rate], velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
