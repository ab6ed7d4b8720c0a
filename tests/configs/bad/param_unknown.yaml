experiment:
  name: bad
  realisations: 2
platforms:
  - name: a
    sensors: [{plugin: aoa}]
    motion: {type: static, position: [0, 0]}
  - name: b
    sensors:
      - {plugin: aoa, params: {sigma: 3}}
    motion: {type: static, position: [1000, 0]}
policies:
  - name: p
    search:
      plugin: fixed
scenario:
  duration_s: 10
  targets:
    - {name: t, initial_state: [0, 10, 2000, 0]}
