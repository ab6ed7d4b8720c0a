experiment:
  name: bad
  realisations: 2
platforms:
  - name: a
    sensors: [{plugin: aoa}]
  - name: b
    sensors:
      - {plugin: aoa}
policies:
  - name: p
    search:
      plugin: fixd
