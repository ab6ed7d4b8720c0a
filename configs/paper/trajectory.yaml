# Paper experiment B (Hanselmann et al., Fig. 6-8): trajectory control. Two
# targets, three AOA sensors (1 deg): two velocity-controlled (p = 8
# directions, q = 3 speeds, v_max = 100 m/s), one flying a scripted straight
# path from (3000, 3000) to (600, 500) over the 80 s run.
#
# Policies so far: a random velocity at each decision (the paper's baseline)
# and a fixed heading. The Renyi-scheduled policies arrive with the reward
# and search plugins.
description: "Paper experiment B: trajectory control"
experiment:
  name: trajectory
  realisations: 200
  seed: 1
  threads: 2
scenario:
  duration_s: 80
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [500, 30, 2500, 0]
    - name: T2
      initial_state: [2500, 0, 500, 25]
platforms:
  - name: C1
    motion: {type: controlled, position: [500, 500], max_speed_mps: 100}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
  - name: C2
    motion: {type: controlled, position: [800, 300], max_speed_mps: 100}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
  - name: S3
    # 3465.5 m in 80 s.
    motion: {type: waypoints, waypoints: [[3000, 3000], [600, 500]], speed_mps: 43.319}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 1}
policies:
  - name: random
    search: {plugin: random}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
  - name: fixed_heading
    search: {plugin: fixed}
    actions:
      - {platform: C1, velocities: {directions: 8, speeds: 3}}
      - {platform: C2, velocities: {directions: 8, speeds: 3}}
