experiment:
  name: bad
  realisations: 2
platforms:
  - name: a
    sensors: [{plugin: aoa}]
  - name: b
    sensors:
      - {plugin: aoa, params: {sigma_deg: three}}
policies:
  - name: p
    search:
      plugin: fixed
