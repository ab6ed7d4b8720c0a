# A well-formed config using the built-in AOA sensor, the fixed baseline and
# a test plugin with a parameter of every type.
description: config test
experiment:
  name: good
  realisations: 3
  seed: 42
  threads: 2
scenario:
  duration_s: 20
  targets:
    - name: t1
      initial_state: [0, 10, 3000, -5]
platforms:
  - name: north
    motion: {type: static, position: [0, 5000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 3}
  - name: south
    motion: {type: controlled, position: [0, 0], max_speed_mps: 50}
    sensors:
      - plugin: aoa
        params:
          sigma_deg: 1.5
          detection_probability: 0.9
policies:
  - name: baseline
    search: {plugin: fixed}
  - name: demo
    search:
      plugin: schema_demo
      params: {gain: 2.5, count: 4, enabled: false, mode: exact, weights: [0, 1.5]}
