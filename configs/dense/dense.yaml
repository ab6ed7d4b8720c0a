# A dense scene: six emitters, two of them side by side 150 m apart, one
# weaving (heading +-40 deg with a period of 60 s at 25 m/s), one appearing
# and one vanishing mid-run, one nearly static with a 5 s scan; two
# velocity-controlled AOA platforms kept 200 m off the estimates, a static
# TDOA station and a far static AOA receiver; P_D 0.7-0.8 and 0.2-0.3 false
# alarms per second per receiver. The close pair and the weaving target are
# what breaks tracks; the planner's decision cost is measured here.
description: "Dense: six emitters (a close pair, a weaving one), four receivers, clutter"
experiment:
  name: dense
  realisations: 60              # Monte Carlo realisations (run --runs overrides)
  seed: 21                      # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 100               # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period
  targets:
    - name: T1                  # the close pair: side by side, 150 m apart, the same course
      initial_state: [1000, 20, 1500, 10]   # [x, vx, y, vy] at its start (m, m/s)
      process_noise_q: 0.1      # white-acceleration intensity (m^2/s^3)
    - name: T2
      initial_state: [1000, 20, 1650, 10]
      process_noise_q: 0.1
      scan_period_s: 2.5
    - name: T3                  # weaving (python3 -m infosched_tools.weaving_path weaving_target.csv 800 3200 25 0 40 60 100)
      trajectory_file: weaving_target.csv
      scan_period_s: 3
    - name: T4                  # appears mid-run
      initial_state: [3500, -15, 800, 10]
      process_noise_q: 0.25
      appear_s: 30              # the target switches on at this time
    - name: T5                  # vanishes mid-run
      initial_state: [2500, 0, 2500, -20]
      process_noise_q: 0.25
      disappear_s: 60           # ... and off at this time
      scan_period_s: 3.5
    - name: T6                  # nearly static, a slow scan
      initial_state: [3200, 0.5, 3200, -0.5]
      process_noise_q: 0.01
      scan_period_s: 5
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  process_noise_q: 0.25         # the filter's q for every track (the weaving target's turns need more than the pair's 0.1)
  birth:
    components: 14              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 8000           # ... to this one (the far receiver is 5 km out)
    velocity_std_mps: 30        # a new track's velocity prior, per axis
    rate_hz: 0.005              # measurements from untracked targets per receiver
  max_hypotheses: 20            # association hypotheses kept
  hypothesis_ratio: 0.001       # ... and none below this share of the best
metrics:
  time_step_s: 1                # metrics every this many seconds
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
  ospa_order: 2                 # ... and order p
  average_from_s: 20            # time averages skip the start
  windows:                      # summary.json's figures over these intervals as well
    - {name: after_30s, from_s: 30, to_s: 100}
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 500], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa             # a sensor plugin (`infosched plugins list`)
        params: {sigma_deg: 1, detection_probability: 0.8}  # bearing noise (deg) and P_D
        false_alarm_rate_hz: 0.25 # Poisson clutter over the bearings, per second
  - name: C2
    motion: {type: controlled, position: [3500, 3800], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.75}
        false_alarm_rate_hz: 0.3
  - name: S3
    motion: {type: static, position: [2000, 0]}  # does not move
    sensors:
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.8}   # time-difference noise (ns), half-baseline r_m (m), P_D
        false_alarm_rate_hz: 0.2
  - name: F4
    motion: {type: static, position: [-3000, 2000]}   # far out to the west
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.7}
        false_alarm_rate_hz: 0.2
policies:
  - name: random
    search: {plugin: random}    # the baseline every scheduled policy is paired against
    actions: &actions           # what each platform may choose, per decision
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5}}   # the paper's order; every planned measurement at once
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    stand_off_m: 200            # controlled platforms keep this far from the estimates
    actions: *actions
  - name: horizon3
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the planner sums one platform's terms at a time
    search: {plugin: horizon, params: {steps: 3}}   # 3 steps ahead, continuous velocities
    stand_off_m: 200
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2, continuous: true}}
      - {platform: C2, velocities: {directions: 8, speeds: 2, continuous: true}}
      - {platform: S3, sensors: [tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
