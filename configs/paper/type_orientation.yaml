# Paper experiment A (Hanselmann et al., Fig. 2-5): choosing sensor type and
# TDOA orientation. Two static sensors that can each measure AOA (3 deg) or
# TDOA (6 ns, r = 50 m); one target whose mean path passes about 80 m from
# the second sensor at t = 39 s. The truth is driven by the same process noise
# the tracker assumes (q = 1 m^2/s^3), so the Cramer-Rao bound is a true bound.
#
# Policies: the paper's baseline, S1 and S2 (Renyi, alpha = 0.5, exhaustive
# over each sensor's choices), and a uniformly random choice for reference.
description: "Paper experiment A: sensor type and orientation"
experiment:
  name: type_orientation
  realisations: 200
  seed: 1
  threads: 2
scenario:
  duration_s: 60
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [500, 50, 3500, -40]   # [x, vx, y, vy] m, m/s
      process_noise_q: 1
tracker:
  process_noise_q: 1          # m^2/s^3, the CV model of paper §II (as the truth's)
  birth:
    components: 12            # N_r: C_r about 0.1 over [r_min, r_max]
    min_range_m: 100
    max_range_m: 6000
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
    - {name: last_40s, from_s: 20, to_s: 60}
platforms:
  - name: S1
    motion: {type: static, position: [1000, 1000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 3}
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50}
  - name: S2
    motion: {type: static, position: [2500, 2000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 3}
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50}
policies:
  - name: baseline          # both sensors AOA always
    search: {plugin: fixed}
    actions:
      - {platform: S1, sensors: [aoa]}
      - {platform: S2, sensors: [aoa]}
  - name: S1                # choose AOA or TDOA, orientation fixed at 0 deg
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: grid}
    lookahead_s: 2
    actions:
      - {platform: S1, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: [0]}}}
      - {platform: S2, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: [0]}}}
  - name: S2                # choose type and orientation, q_phi = 8: 0, 22.5, ..., 157.5 deg
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: grid}
    lookahead_s: 2
    actions:
      - {platform: S1, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 8}}}}
      - {platform: S2, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 8}}}}
  - name: random            # uniformly random type and orientation (reference)
    search: {plugin: random}
    actions:
      - {platform: S1, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 8}}}}
      - {platform: S2, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 8}}}}
