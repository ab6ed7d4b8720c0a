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
description: "Stress: a target vanishes under the platform that flew onto it, in heavy clutter"
experiment:
  name: stress_vanishing_under_platform
  realisations: 100
  seed: 5
  threads: 2
scenario:
  duration_s: 60
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [1500, 4, 1800, -3]
      process_noise_q: 0.25
      disappear_s: 35
tracker:
  process_noise_q: 0.25
  birth:
    components: 12
    min_range_m: 100
    max_range_m: 6000
    velocity_std_mps: 40
    rate_hz: 0.005
  max_hypotheses: 400
  hypothesis_ratio: 0.001
metrics:
  time_step_s: 1
  ospa_cutoff_m: 500
  ospa_order: 2
  average_from_s: 20
  windows:
    - {name: after_target_gone, from_s: 36, to_s: 60}
platforms:
  - name: C1
    motion: {type: controlled, position: [1000, 1200], max_speed_mps: 60}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1, detection_probability: 0.9}, false_alarm_rate_hz: 0.5}
  - name: S2
    motion: {type: static, position: [3200, 600]}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1.5, detection_probability: 0.9}, false_alarm_rate_hz: 0.5}
  - name: S3
    motion: {type: static, position: [600, 3400]}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1.5, detection_probability: 0.9}, false_alarm_rate_hz: 0.5}
policies:
  - name: random
    search: {plugin: random}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
  - name: renyi_stand_off
    reward: {plugin: renyi, params: {alpha: 0.5, mode: separable}}
    search: {plugin: coordinate}
    stand_off_m: 300
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 2}}
