# Paper experiment B (Hanselmann et al., Fig. 6-8): trajectory control. Two
# targets, three AOA sensors (1 deg): two velocity-controlled (p = 8
# directions, q = 3 speeds, v_max = 100 m/s), one flying a scripted straight
# path from (3000, 3000) to (600, 500) over the 80 s run. The paper leaves q open
# here: q = 0.25 m^2/s^3 for truth and tracker keeps the targets near the
# paper's straight paths (about 200 m spread at the end) and the bound valid.
#
# Policies: random velocities (the paper's reference), Renyi-scheduled
# coordinate search over the grid (the paper's), and the quasi-continuous
# weighted-best and continuous NLopt variants.
description: "Paper experiment B: trajectory control"
experiment:
  name: trajectory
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
  - name: random            # a random grid velocity at each decision
    search: {plugin: random}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: scheduled         # Renyi, alpha = 0.5, coordinate search over the p x q grid
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    lookahead_s: 2
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: weighted_best     # blend of the best 3 grid velocities
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: weighted_best, params: {k: 3}}
    lookahead_s: 2
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 3, continuous: true}}
  - name: nlopt             # continuous velocity from the best grid action
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: nlopt, params: {algorithm: LN_BOBYQA, max_evaluations: 20}}
    lookahead_s: 2
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 3, continuous: true}}
