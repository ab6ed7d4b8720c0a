# Stress case: no target is ever present (one is configured but appears after
# the run ends), three static receivers with 0.5 false alarms per second each.
# The tracker must report no track: every reported track here is false.
description: "Stress: clutter only"  # shown in run headers and summary.json
experiment:
  name: stress_clutter_only     # names the default output folder, results/<name>
  realisations: 100             # Monte Carlo realisations (run --runs overrides)
  seed: 3                       # every random stream is keyed by it and the realisation
  threads: 2                    # realisations run in parallel
scenario:
  duration_s: 60                # simulated time of a realisation
  scan_period_s: 2              # each emitter's beam sweeps once per period
  targets:
    - name: never
      initial_state: [2000, 0, 2000, 0]  # [x, vx, y, vy] at its start (m, m/s)
      appear_s: 1000            # after the run ends: never present
tracker:                        # the tracker's settings; every other key at its default (docs/config.md)
  birth:
    components: 12              # range-parameterised pieces of a new track along its bearing
    min_range_m: 100            # ... spread from this range
    max_range_m: 6000           # ... to this one
    velocity_std_mps: 40        # a new track's velocity prior, per axis
    rate_hz: 0.001              # measurements from untracked targets per receiver
  max_hypotheses: 20            # association hypotheses kept
metrics:
  time_step_s: 1                # metrics every this many seconds
  ospa_cutoff_m: 500            # OSPA/GOSPA cut-off c
platforms:
  - name: A
    motion: {type: static, position: [0, 0]}  # does not move
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1}, false_alarm_rate_hz: 0.5}   # a sensor plugin (`infosched plugins list`)
  - name: B
    motion: {type: static, position: [4000, 0]}  # does not move
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1}, false_alarm_rate_hz: 0.5}
  - name: C
    motion: {type: static, position: [2000, 4000]}  # does not move
    sensors:
      - {plugin: aoa, params: {sigma_deg: 1}, false_alarm_rate_hz: 0.5}
policies:
  - name: fixed
    search: {plugin: fixed}     # always the first action
