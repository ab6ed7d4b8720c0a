# Stress case: a controlled platform that chooses its sensor while it moves.
# Three emitters with their own scan periods (T2 appears at 20 s, T3
# disappears at 70 s; up to 45 m/s), four platforms: C1 velocity-controlled
# at 80 m/s choosing AOA or TDOA (6 orientations) as it flies, C2 controlled
# with AOA, S3 static choosing AOA or TDOA, W4 scripted. P_D 0.85 and 0.1 false
# alarms per second on every receiver. Policies: random, Renyi and KL with
# coordinate search in each reward's default mode, Renyi in separable mode.
description: "Stress: sensor choice while moving, targets that come and go, clutter"
experiment:
  name: stress_moving_sensor_choice
  realisations: 100
  seed: 7
  threads: 2
scenario:
  duration_s: 90
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [800, 30, 3000, -12]
      process_noise_q: 0.25
    - name: T2                      # appears mid-run, fast
      initial_state: [3800, -40, 1000, 20]
      process_noise_q: 0.25
      appear_s: 20
      scan_period_s: 3
    - name: T3                      # disappears mid-run
      initial_state: [2200, 6, 500, 25]
      process_noise_q: 0.25
      disappear_s: 70
      scan_period_s: 4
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
    - {name: appearing, from_s: 20, to_s: 45}
platforms:
  - name: C1
    motion: {type: controlled, position: [400, 400], max_speed_mps: 80}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
  - name: C2
    motion: {type: controlled, position: [3600, 3600], max_speed_mps: 80}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
  - name: S3
    motion: {type: static, position: [2000, 2000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 4200], [4200, 4200]], speed_mps: 40}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
policies:
  - name: random
    search: {plugin: random}
    actions: &actions
      - {platform: C1, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 6}}},
         velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 6}}}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: joint}}
    search: {plugin: coordinate}
    actions: *actions
  - name: kl
    reward: {plugin: kl, params: {mode: joint}}
    search: {plugin: coordinate}
    actions: *actions
  - name: renyi_separable
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    actions: *actions
