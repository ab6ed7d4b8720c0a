# Stress case: no target is ever present (one is configured but appears after
# the run ends), three static receivers with 0.5 false alarms per second each.
# The tracker must report no track: every reported track here is false.
description: "Stress: clutter only"
experiment:
  name: stress_clutter_only
  realisations: 100
  seed: 3
  threads: 2
scenario:
  duration_s: 60
  scan_period_s: 2
  targets:
    - name: never
      initial_state: [2000, 0, 2000, 0]
      appear_s: 1000
tracker:
  birth:
    components: 12
    min_range_m: 100
    max_range_m: 6000
    velocity_std_mps: 40
    rate_hz: 0.001
  max_hypotheses: 20
metrics:
  time_step_s: 1
  ospa_cutoff_m: 500
platforms:
  - name: A
    motion: {type: static, position: [0, 0]}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1}, false_alarm_rate_hz: 0.5}
  - name: B
    motion: {type: static, position: [4000, 0]}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1}, false_alarm_rate_hz: 0.5}
  - name: C
    motion: {type: static, position: [2000, 4000]}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1}, false_alarm_rate_hz: 0.5}
policies:
  - name: fixed
    search: {plugin: fixed}
