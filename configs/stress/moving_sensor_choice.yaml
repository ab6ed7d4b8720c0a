# Stress case: a controlled platform that chooses its sensor while it moves.
# Three emitters with their own scan periods (T2 appears at 20 s, T3
# disappears at 70 s; up to 45 m/s), four platforms: C1 velocity-controlled
# at 80 m/s choosing AOA or TDOA (6 orientations) as it flies, C2 controlled
# with AOA, S3 static choosing AOA or TDOA, W4 scripted. P_D 0.85 and 0.1 false
# alarms per second on every receiver. Policies: random, Renyi and KL with
# coordinate search in each reward's default mode, Renyi in separable mode.
description: "Stress: sensor choice while moving, targets that come and go, clutter"   # shown in run headers and summary.json
experiment:
  name: stress_moving_sensor_choice  # names the default output folder, results/<name>
  realisations: 100             # Monte Carlo realisations (run --runs overrides)
  seed: 7                       # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 90                # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period
  targets:
    - name: T1
      initial_state: [800, 30, 3000, -12]  # [x, vx, y, vy] at its start (m, m/s)
      process_noise_q: 0.25     # white-acceleration intensity (m^2/s^3)
    - name: T2                      # appears mid-run, fast
      initial_state: [3800, -40, 1000, 20]
      process_noise_q: 0.25
      appear_s: 20              # the target switches on at this time
      scan_period_s: 3
    - name: T3                      # disappears mid-run
      initial_state: [2200, 6, 500, 25]
      process_noise_q: 0.25
      disappear_s: 70           # ... and off at this time
      scan_period_s: 4
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  process_noise_q: 0.25         # the filter's q for every track
  birth:
    components: 12              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 6000           # ... to this one
    velocity_std_mps: 40        # a new track's velocity prior, per axis
    rate_hz: 0.005              # measurements from untracked targets per receiver
  max_hypotheses: 20            # association hypotheses kept
  hypothesis_ratio: 0.001       # ... and none below this share of the best
metrics:
  time_step_s: 1                # metrics every this many seconds
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
  ospa_order: 2                 # ... and order p
  average_from_s: 20            # time averages skip the start
  windows:                      # summary.json's figures over these intervals as well
    - {name: after_30s, from_s: 30, to_s: 90}
    - {name: appearing, from_s: 20, to_s: 45}
platforms:
  - name: C1
    motion: {type: controlled, position: [400, 400], max_speed_mps: 80}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa             # a sensor plugin (`infosched plugins list`)
        params: {sigma_deg: 1, detection_probability: 0.85}  # bearing noise (deg) and P_D
        false_alarm_rate_hz: 0.1  # Poisson clutter over the bearings, per second
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.85}   # time-difference noise (ns), half-baseline r_m (m), P_D
        false_alarm_rate_hz: 0.1
  - name: C2
    motion: {type: controlled, position: [3600, 3600], max_speed_mps: 80}   # a policy chooses its velocity, up to max_speed_mps
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
  - name: S3
    motion: {type: static, position: [2000, 2000]}  # does not move
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
  - name: W4
    motion: {type: waypoints, waypoints: [[0, 4200], [4200, 4200]], speed_mps: 40}   # flies its waypoints at speed_mps, whatever the policy
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1.5, detection_probability: 0.85}
        false_alarm_rate_hz: 0.1
policies:
  - name: random
    search: {plugin: random}    # the baseline every scheduled policy is paired against
    actions: &actions           # what each platform may choose, per decision
      - {platform: C1, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 6}}},
         velocities: {directions: 8, speeds: 2}}
      - {platform: C2, velocities: {directions: 8, speeds: 2}}
      - {platform: S3, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 6}}}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: joint}}   # the paper's order; every planned measurement at once
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions: *actions
  - name: kl
    reward: {plugin: kl, params: {mode: joint}}  # expected KL divergence, every planned measurement at once
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions: *actions
  - name: renyi_separable
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}   # the paper's order; one platform's term at a time
    search: {plugin: coordinate}  # platforms in turn until no choice changes
    actions: *actions
