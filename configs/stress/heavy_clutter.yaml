# Stress case: the mixed scenario of mixed.yaml (three emitters that come and
# go, four platforms of mixed kinds, P_D 0.9) under heavy clutter: 0.5 false
# alarms per second per receiver, five times mixed.yaml's.
description: "Stress: mixed scenario, 0.5 false alarms per second per receiver"   # shown in run headers and summary.json
experiment:
  name: stress_heavy_clutter    # names the default output folder, results/<name>
  # 400, not 100: RMS/PCRLB is heavy-tailed over realisations here (a few in
  # which a false alarm near a target is taken for it carry much of the
  # squared error); at 100 its 95% interval is about +-0.2.
  realisations: 400             # Monte Carlo realisations (run --runs overrides)
  seed: 7                       # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 90                # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period
  targets:
    - name: T1
      initial_state: [600, 25, 3200, -8]  # [x, vx, y, vy] at its start (m, m/s)
      process_noise_q: 0.25     # white-acceleration intensity (m^2/s^3)
    - name: T2                      # appears mid-run
      initial_state: [3600, -20, 1200, 12]
      process_noise_q: 0.25
      appear_s: 25              # the target switches on at this time
      scan_period_s: 3
    - name: T3                      # disappears mid-run
      initial_state: [2200, 4, 400, 28]
      process_noise_q: 0.25
      disappear_s: 60           # ... and off at this time
      scan_period_s: 2.5
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  process_noise_q: 0.25         # the filter's q for every track
  birth:
    components: 12              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 6000           # ... to this one
    velocity_std_mps: 40        # a new track's velocity prior, per axis
    rate_hz: 0.005              # measurements from untracked targets per receiver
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
  max_hypotheses: 400           # association hypotheses kept
  hypothesis_ratio: 0.001       # ... and none below this share of the best
metrics:
  time_step_s: 1                # metrics every this many seconds
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
  ospa_order: 2                 # ... and order p
  average_from_s: 20            # time averages skip the start
  windows:                      # summary.json's figures over these intervals as well
    - {name: after_30s, from_s: 30, to_s: 90}
platforms:
  - name: C1
    motion: {type: controlled, position: [400, 400], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa             # a sensor plugin (`infosched plugins list`)
        params: {sigma_deg: 1, detection_probability: 0.9}  # bearing noise (deg) and P_D
        false_alarm_rate_hz: 0.5  # Poisson clutter over the bearings, per second
  - name: C2
    motion: {type: controlled, position: [3600, 3600], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
  - name: S3
    motion: {type: static, position: [2000, 2000]}  # does not move
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.9}   # time-difference noise (ns), half-baseline r_m (m), P_D
        false_alarm_rate_hz: 0.5
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 4200], [4200, 4200]], speed_mps: 40}   # flies its waypoints at speed_mps, whatever the policy
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.9}
        false_alarm_rate_hz: 0.5
policies:
  - name: random
    search: {plugin: random}    # the baseline every scheduled policy is paired against
    actions:                    # what each platform may choose, per decision
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the paper's order; one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: kl
    reward: {plugin: kl, params: {mode: separable}}  # expected KL divergence, one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
