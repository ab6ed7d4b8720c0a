# The plugin guide's bearing-and-range sensor (docs/writing-a-plugin.md,
# my_range_bearing) on a controlled platform beside a static AOA station:
# a two-dimensional sensor from the author's path, tracked and scheduled
# end to end (tests/integration/guide_range_bearing.py).
description: "A bearing and range receiver from the plugin guide on a moving platform"
experiment: {name: rb, realisations: 12, seed: 1, threads: 2}
scenario:
  duration_s: 60
  scan_period_s: 2
  targets:
    - {name: T1, initial_state: [1500, 10, 2500, -5]}
    - {name: T2, initial_state: [3000, -8, 1000, 6]}
tracker: {process_noise_q: 1}
metrics: {average_from_s: 20}
platforms:
  - name: uav
    motion: {type: controlled, position: [0, 0], max_speed_mps: 50}
    sensors:
      - {plugin: my_range_bearing, params: {sigma_deg: 1, sigma_m: 20, max_range_m: 6000, detection_probability: 0.9}, false_alarm_rate_hz: 0.05}
  - name: station
    motion: {type: static, position: [3000, 3000]}
    sensors:
      - {plugin: aoa, params: {sigma_deg: 2}}
policies:
  - name: random
    search: {plugin: random}
    actions: &c
      - {platform: uav, velocities: {directions: 8, speeds: 2}}
  - name: renyi
    reward: {plugin: renyi, params: {alpha: 0.5}}
    search: {plugin: coordinate}
    actions: *c
