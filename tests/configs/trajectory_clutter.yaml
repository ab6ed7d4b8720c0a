# Scenario B (configs/paper/trajectory.yaml) with P_D = 0.9 and 0.2 false
# alarms per second per sensor: the tracker must still hold both targets.
description: "Paper experiment B: trajectory control"
experiment:
  name: trajectory_clutter
  realisations: 200
  seed: 1
  threads: 2
scenario:
  duration_s: 80
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [500, 30, 2500, 0]
      process_noise_q: 0.25
    - name: T2
      initial_state: [2500, 0, 500, 25]
      process_noise_q: 0.25
tracker:
  process_noise_q: 0.25          # m^2/s^3, the CV model of paper §II (as the truth's)
  birth:
    components: 12            # N_r: C_r about 0.1 over [r_min, r_max]
    min_range_m: 100
    max_range_m: 5000
    velocity_std_mps: 50
    rate_hz: 0.001
  max_hypotheses: 20
  hypothesis_ratio: 0.001
  death_after_s: 6
metrics:
  time_step_s: 1
  ospa_cutoff_m: 500
  ospa_order: 2
  average_from_s: 10          # summary averages skip the initial transient
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 500], max_speed_mps: 100}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.2
  - name: C2
    motion: {type: controlled, position: [800, 300], max_speed_mps: 100}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.2
  - name: S3
    # 3465.5 m in 80 s.
    motion: {type: waypoints, waypoints: [[3000, 3000], [600, 500]], speed_mps: 43.319}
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
  - name: fixed_heading
    search: {plugin: fixed}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
