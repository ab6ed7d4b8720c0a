# Stress case kept from heavy_clutter's worst realisation (there, a
# scheduled platform flew onto a target; the target went and a track stayed
# next to the platform for 20 s, which the metrics paired with an untracked
# target 440-650 m off; `infosched track --associations` later showed that
# track living mostly on that untracked target's bearings: docs/results.md).
# This case keeps the platform over a vanishing target. Here: one target that disappears at 35 s, a
# controlled AOA platform 800 m from it and free to close in, two static AOA
# receivers, 0.5 false alarms per second per receiver. Without a stand-off the
# Renyi policy flies onto the target: RMS/PCRLB far above 1 (the bound of a
# bearing taken from metres away is not reached by the tracker) and more
# false-track GOSPA than random once the target has gone (window
# after_target_gone). The stand-off policy keeps 300 m.
description: "Stress: a target vanishes under the platform that flew onto it, in heavy clutter"   # shown in run headers and summary.json
experiment:
  name: stress_vanishing_under_platform  # names the default output folder, results/<name>
  realisations: 100             # Monte Carlo realisations (run --runs overrides)
  seed: 5                       # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 60                # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period
  targets:
    - name: T1
      initial_state: [1500, 4, 1800, -3]  # [x, vx, y, vy] at its start (m, m/s)
      process_noise_q: 0.25     # white-acceleration intensity (m^2/s^3)
      disappear_s: 35           # ... and off at this time
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  process_noise_q: 0.25         # the filter's q for every track
  birth:
    components: 12              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 6000           # ... to this one
    velocity_std_mps: 40        # a new track's velocity prior, per axis
    rate_hz: 0.005              # measurements from untracked targets per receiver
  max_hypotheses: 400           # association hypotheses kept
  hypothesis_ratio: 0.001       # ... and none below this share of the best
metrics:
  time_step_s: 1                # metrics every this many seconds
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
  ospa_order: 2                 # ... and order p
  average_from_s: 20            # time averages skip the start
  windows:                      # summary.json's figures over these intervals as well
    - {name: after_target_gone, from_s: 36, to_s: 60}
platforms:
  - name: C1
    motion: {type: controlled, position: [1000, 1200], max_speed_mps: 60}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1, detection_probability: 0.9}, false_alarm_rate_hz: 0.5}   # a sensor plugin (`infosched plugins list`)
  - name: S2
    motion: {type: static, position: [3200, 600]}  # does not move
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1.5, detection_probability: 0.9}, false_alarm_rate_hz: 0.5}
  - name: S3
    motion: {type: static, position: [600, 3400]}  # does not move
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1.5, detection_probability: 0.9}, false_alarm_rate_hz: 0.5}
policies:
  - name: random
    search: {plugin: random}    # the baseline every scheduled policy is paired against
    actions:                    # what each platform may choose, per decision
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the paper's order; one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
  - name: renyi_stand_off
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the paper's order; one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    stand_off_m: 300            # controlled platforms keep this far from the estimates
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
