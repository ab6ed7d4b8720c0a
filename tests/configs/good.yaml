# A well-formed config using the built-in AOA sensor, the fixed baseline and
# a test plugin with a parameter of every type.
description: config test
experiment:
  name: good
  realisations: 3
  seed: 42
  threads: 2
platforms:
  - name: north
    sensors:
      - plugin: aoa
        params: {sigma_deg: 3}
  - name: south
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
