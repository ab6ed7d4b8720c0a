# Stress case: heavy_clutter.yaml with a 150 m stand-off for the scheduled
# policies. Without one their platforms fly to within metres of a target
# (the linearised reward grows without bound as the range shrinks); there a
# false alarm's bearing can be explained by the track almost as well as by
# clutter, and one taken for the target moves the estimate by as much as the
# range with a covariance that shrinks by the range squared: the mean NEES of
# heavy_clutter's KL policy is dominated by such realisations. This file
# measures the same scenario with the platforms kept off.
description: "Stress: heavy clutter, scheduled platforms kept 150 m off the targets"   # shown in run headers and summary.json
experiment:
  name: stress_heavy_clutter_stand_off  # names the default output folder, results/<name>
  # 400, not 100: the scheduled policies' RMS/PCRLB is heavy-tailed over
  # realisations (a few with a false alarm taken near a target carry much of
  # the squared error). At 100 realisations its 95% interval was 1.04-1.54
  # around 1.31, too wide to say whether it meets 1.3.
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
  # The budget of heavy_clutter.yaml, for the reasons given there (measured
  # with tentative tracks still branching; they are shared now).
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
    stand_off_m: 150            # controlled platforms keep this far from the estimates
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: kl
    reward: {plugin: kl, params: {mode: separable}}  # expected KL divergence, one platform's term at a time
    stand_off_m: 150
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
