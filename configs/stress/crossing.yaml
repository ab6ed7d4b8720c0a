# Stress case: two targets whose paths cross at (2000, 2000) at t = 40 s,
# seen by two velocity-controlled AOA platforms and one static one, with
# P_D 0.9 and 0.2 false alarms per second per receiver. The tracks must keep
# their identities (label switches) and the number of targets through the
# crossing. The controlled platforms are free to close in on the targets.
description: "Stress: two crossing targets with clutter"
experiment:
  name: stress_crossing
  realisations: 100             # Monte Carlo realisations (run --runs overrides)
  seed: 11                      # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 80                # the paths cross at t = 40 s
  scan_period_s: 2              # each emitter's beam sweeps every 2 s
  targets:
    - name: T1
      initial_state: [400, 40, 2000, 0]   # [x, vx, y, vy]: east at 40 m/s
      process_noise_q: 0.1      # m^2/s^3: a near-straight path
    - name: T2
      initial_state: [2000, 0, 400, 40]   # north at 40 m/s
      process_noise_q: 0.1
tracker:
  process_noise_q: 0.1          # the truth's own q
  birth:
    components: 12              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from 100 m
    max_range_m: 6000           # ... to 6 km
    velocity_std_mps: 40        # a new track's velocity prior, per axis
    rate_hz: 0.005              # measurements from untracked targets per receiver, against 0.2 false alarms
  max_hypotheses: 20            # association hypotheses kept
  hypothesis_ratio: 0.001       # ... and none below this share of the best
metrics:
  time_step_s: 1                # metrics every second
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
  ospa_order: 2                 # ... and order p
  average_from_s: 20            # time averages skip the first 20 s
  windows:
    - {name: crossing, from_s: 30, to_s: 50}   # summary.json's figures over the crossing itself
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 3500], max_speed_mps: 80}   # a policy chooses its velocity
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}   # bearing noise and P_D
        false_alarm_rate_hz: 0.2  # Poisson clutter over the bearings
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
  - name: random                # the baseline every scheduled policy is paired against
    search: {plugin: random}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}   # 8 headings x 3 speeds, and standing still
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the paper's order; one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: nlopt
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: nlopt, params: {algorithm: LN_BOBYQA, max_evaluations: 20}}   # continuous velocities from the grid's best
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 3, continuous: true}}
