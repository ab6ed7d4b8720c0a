experiment: {name: csv_backwards}
scenario:
  duration_s: 10
  targets:
    - {name: T, trajectory_file: backwards.csv}
platforms:
  - {name: P, motion: {type: static, position: [0, 0]}, sensors: [{plugin: aoa}]}
policies:
  - {name: p, search: {plugin: fixed}}
