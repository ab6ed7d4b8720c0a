experiment:
  name: bad
  seed: 1
  realisatons: 5
platforms: []
policies: []
