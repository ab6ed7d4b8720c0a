# Stress case: a target that appears far from where the platforms are. Two
# emitters are tracked from the start near the two controlled platforms; T3
# switches on at 20 s about 6 km away, where P_D has fallen to a quarter
# (P_D halves at 4 km), so it is found sooner by a platform that goes looking.
# A static and a scripted receiver measure too. P_D 0.9 at short range and
# 0.1 false alarms per second on every receiver. The tracker keeps the
# intensity of targets not yet detected over the 8 km square. Policies:
# random; Renyi and KL with coordinate search in each reward's default mode
# and Renyi separable, each also rewarded for finding targets not yet
# detected (scripts/study.py run undetected_weight compares the same policy
# on its tracks alone).
description: "Stress: a target appearing far from the platforms, range-dependent P_D, clutter"   # shown in run headers and summary.json
experiment:
  name: stress_far_appearance   # names the default output folder, results/<name>
  realisations: 100             # Monte Carlo realisations (run --runs overrides)
  seed: 13                      # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 100               # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period
  targets:
    - name: T1
      initial_state: [1200, 10, 900, 5]  # [x, vx, y, vy] at its start (m, m/s)
      process_noise_q: 0.25     # white-acceleration intensity (m^2/s^3)
    - name: T2
      initial_state: [300, 5, 2200, -8]
      process_noise_q: 0.25
      scan_period_s: 3
    - name: T3                      # appears far away
      initial_state: [6200, -15, 5600, -10]
      process_noise_q: 0.25
      appear_s: 20              # the target switches on at this time
      scan_period_s: 2.5
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  process_noise_q: 0.25         # the filter's q for every track
  birth:
    components: 16              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 12000          # ... to this one
    velocity_std_mps: 30        # a new track's velocity prior, per axis
    rate_hz: 0.005              # measurements from untracked targets per receiver
  undetected:                   # where targets not yet detected may be (docs/config.md)
    x_min_m: 0                  # the region, 8 km square: from this x
    x_max_m: 8000               # ... to this x
    y_min_m: 0                  # ... and from this y
    y_max_m: 8000               # ... to this one
    cell_m: 2000                # 16 cells
    expected_targets: 1         # undetected in the region at t = 0
    appearance_rate_hz: 0.01    # one new target per 100 s, anywhere in it
  max_hypotheses: 20            # association hypotheses kept
  hypothesis_ratio: 0.001       # ... and none below this share of the best
metrics:
  time_step_s: 1                # metrics every this many seconds
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
  ospa_order: 2                 # ... and order p
  average_from_s: 20            # time averages skip the start
  windows:                      # summary.json's figures over these intervals as well
    - {name: after_30s, from_s: 30, to_s: 100}
    - {name: appearing, from_s: 20, to_s: 50}
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 500], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa             # a sensor plugin (`infosched plugins list`)
        params: {sigma_deg: 1, detection_probability: 0.9, detection_half_range_m: 4000}   # bearing noise (deg), P_D close in, and the range where it has halved
        false_alarm_rate_hz: 0.1  # Poisson clutter over the bearings, per second
  - name: C2
    motion: {type: controlled, position: [800, 1800], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
  - name: S3
    motion: {type: static, position: [2000, 0]}  # does not move
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 3000], [3000, 3000]], speed_mps: 30}   # flies its waypoints at speed_mps, whatever the policy
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.9, detection_half_range_m: 4000}
        false_alarm_rate_hz: 0.1
policies:
  - name: random
    search: {plugin: random}    # the baseline every scheduled policy is paired against
    actions: &actions           # what each platform may choose, per decision
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5}}  # the paper's order; every planned measurement at once
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    undetected_weight: 100      # finding a target not yet detected counts too
    actions: *actions
  - name: kl
    reward: {plugin: kl}        # expected KL divergence, every planned measurement at once
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    undetected_weight: 100      # ... and finding targets not yet detected
    actions: *actions
  - name: renyi_separable
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the paper's order; one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    undetected_weight: 100      # ... and finding targets not yet detected
    actions: *actions
