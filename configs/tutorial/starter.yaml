# A first scheduled experiment: two emitters, a UAV that chooses its velocity
# and a ground station that chooses between AOA and TDOA, each decision made
# by the expected Renyi divergence against a random baseline.
description: "Tutorial: a controlled AOA platform and a static AOA/TDOA station"
experiment:
  name: starter
  realisations: 40          # Monte Carlo runs per policy, on common random numbers
  seed: 1                   # the same seed gives the same results, byte for byte
  threads: 2
scenario:
  duration_s: 60
  scan_period_s: 2          # each emitter is heard once per scan
  targets:
    - name: T1
      initial_state: [1500, 10, 2500, -5]   # x (m), vx (m/s), y (m), vy (m/s)
    - name: T2
      initial_state: [3000, -8, 1000, 6]
tracker:
  process_noise_q: 1        # q of the constant-velocity model (m^2/s^3)
metrics:
  average_from_s: 20        # time averages skip the first bearings' transient
platforms:
  - name: uav
    motion: {type: controlled, position: [0, 0], max_speed_mps: 50}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1, detection_probability: 0.9}
        false_alarm_rate_hz: 0.05           # clutter, uniform over the bearings
  - name: station
    motion: {type: static, position: [3000, 3000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2}
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50}      # two receivers 50 m apart
policies:
  - name: random            # the baseline: an action drawn at random each time
    search: {plugin: random}
    actions: &choices
      - {platform: uav, velocities: {directions: 8, speeds: 2}}
      - {platform: station, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: {count: 4}}}}
  - name: renyi             # maximise the expected Renyi divergence (alpha 0.5)
    reward: {plugin: renyi, params: {alpha: 0.5}}
    search: {plugin: coordinate}            # one platform at a time, until nothing changes
    lookahead_s: 2          # score each action where it leaves the platforms in 2 s
    actions: *choices
