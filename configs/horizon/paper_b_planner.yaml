# Paper experiment B (configs/paper/trajectory.yaml: two targets, two
# velocity-controlled AOA platforms and one scripted) with the long-horizon
# planner: Renyi (alpha = 0.5) summed over h = 3 decision intervals, the
# belief's covariances propagated along the plan, velocities by Ceres L-BFGS
# (search plugin `horizon`). Both policies keep the 300 m stand-off; the
# coordinate grid is the paper's policy and the reference of the paired
# comparisons.
description: "Paper experiment B with the horizon planner (h = 3) against the coordinate grid"
experiment:
  name: trajectory_horizon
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
  windows:                    # paired comparisons against the first policy
    - {name: first_half, from_s: 0, to_s: 40}
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 500], max_speed_mps: 100}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
  - name: C2
    motion: {type: controlled, position: [800, 300], max_speed_mps: 100}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
  - name: S3
    # 3465.5 m in 80 s.
    motion: {type: waypoints, waypoints: [[3000, 3000], [600, 500]], speed_mps: 43.319}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
policies:
  - name: scheduled         # the paper's: Renyi, coordinate search over the 8 x 3 grid
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    lookahead_s: 2
    stand_off_m: 300
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: horizon3          # Renyi summed over 3 steps of 2 s, continuous velocities
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: horizon, params: {steps: 3}}
    lookahead_s: 2
    stand_off_m: 300
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 3, continuous: true}}
  - name: horizon5          # the same over 5 steps
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: horizon, params: {steps: 5}}
    lookahead_s: 2
    stand_off_m: 300
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 3, continuous: true}}
