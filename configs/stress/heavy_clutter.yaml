# Stress case: the mixed scenario of mixed.yaml (three emitters that come and
# go, four platforms of mixed kinds, P_D 0.9) under heavy clutter: 0.5 false
# alarms per second per receiver, five times mixed.yaml's.
description: "Stress: mixed scenario, 0.5 false alarms per second per receiver"
experiment:
  name: stress_heavy_clutter
  # 400, not 100: RMS/PCRLB is heavy-tailed over realisations here (a few in
  # which a false alarm near a target is taken for it carry much of the
  # squared error); at 100 its 95% interval is about +-0.2.
  realisations: 400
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
  # Heavy clutter needs a large hypothesis budget: the weight spreads over
  # many hypotheses (the best one holds about 2%), and with too few the right
  # association history of a real target is pruned. Measured at 100
  # realisations, with tentative tracks still branching (they filled most of
  # the budget then): with 60 a few realisations reach NEES 1000+ (mean NEES
  # 24-29); with 200 Renyi's mean NEES is 10.3, one realisation (66: a
  # platform within 10-25 m of T1 takes a false alarm for it) at 426; with
  # 400 it is 5.1 (that realisation 20) and KL's 5.2, at 1.4x the run time
  # of 200. Tentative tracks are shared now (tentative_update: marginal, the
  # default), which is what keeps a new target's track from being pruned.
  max_hypotheses: 400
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
        false_alarm_rate_hz: 0.5
  - name: C2
    motion: {type: controlled, position: [3600, 3600], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
  - name: S3
    motion: {type: static, position: [2000, 2000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 4200], [4200, 4200]], speed_mps: 40}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
policies:
  - name: random
    search: {plugin: random}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: kl
    reward: {plugin: kl, params: {mode: separable}}
    search: {plugin: coordinate}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
