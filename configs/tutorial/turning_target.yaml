# Bring your own data: a manoeuvring target recorded in a CSV file (it turns
# left through 90 degrees between t = 30 and 60 s), two static AOA sensors
# sampling at a fixed rate of 1 Hz, and a tracker started from a known
# initial track with birth switched off.
description: "Tutorial: turning target from a file, fixed-rate AOA sensors, known initial track"
experiment:
  name: turning_target
  realisations: 50
  seed: 3
  threads: 2
scenario:
  duration_s: 90
  targets:
    - name: T1
      trajectory_file: turning_target.csv   # time_s, x_m, y_m (velocities differentiated)
tracker:
  process_noise_q: 5          # the turn needs more manoeuvre noise than a straight flight
  birth: {rate_hz: 0}         # no new targets: the known track is all there is
  initial_tracks:
    - mean: [0, 40, 2000, 0]
      covariance: [[2500, 0, 0, 0], [0, 100, 0, 0], [0, 0, 2500, 0], [0, 0, 0, 100]]
  death_after_s: 30
metrics:
  ospa_cutoff_m: 1000
platforms:
  - name: west
    motion: {type: static, position: [-1000, 0]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
        arrival: {type: fixed_rate, period_s: 1, phase_s: 0.1, jitter_s: 0.05}
  - name: east
    motion: {type: static, position: [3000, 0]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
        arrival: {type: fixed_rate, period_s: 1, phase_s: 0.6}
policies:
  - name: both_aoa
    search: {plugin: fixed}
