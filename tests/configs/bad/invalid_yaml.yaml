experiment:
  name: [oops
platforms: {
