# Stress case: two emitters 800 m apart whose courses converge (10 m/s of
# closing speed across a 25 m/s course), within 200 m from t = 60 s and 50 m
# at the end; scans 2 and 3 s; two velocity-controlled AOA platforms and a
# static one, P_D 0.9, 0.1 false alarms per second per receiver. The tracks
# must not merge as the two come together, nor swap labels.
description: "Stress: two targets converging from 800 m to 50 m apart"
experiment:
  name: stress_close_converging  # names the default output folder, results/<name>
  realisations: 100             # Monte Carlo realisations (run --runs overrides)
  seed: 32                      # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 75                # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period (unless its own is given)
  targets:
    - name: T1
      initial_state: [800, 25, 1600, 5]   # [x, vx, y, vy] at its start (m, m/s)
      process_noise_q: 0.002    # white-acceleration intensity (m^2/s^3): a near-straight course
    - name: T2
      initial_state: [800, 25, 2400, -5]  # 800 m to the north, closing at 10 m/s
      process_noise_q: 0.002
      scan_period_s: 3
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  process_noise_q: 0.01         # the filter's q for every track (above the truth's, which it does not know)
  birth:
    components: 12              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 6000           # ... to this one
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
    - {name: close, from_s: 55, to_s: 75}   # while the pair is closest
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 4000], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa             # a sensor plugin (`infosched plugins list`)
        params: {sigma_deg: 1, detection_probability: 0.9}  # bearing noise (deg) and P_D
        false_alarm_rate_hz: 0.1  # Poisson clutter over the bearings, per second
  - name: C2
    motion: {type: controlled, position: [2500, 0], max_speed_mps: 60}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
  - name: S3
    motion: {type: static, position: [4000, 3500]}   # does not move
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.9}
        false_alarm_rate_hz: 0.1
policies:
  - name: random                # the baseline every scheduled policy is paired against
    search: {plugin: random}
    actions: &moves             # what each platform may choose, per decision
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5}}   # the paper's order; both platforms' bearings together (joint mode)
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    stand_off_m: 200            # controlled platforms keep this far from the estimates
    actions: *moves
