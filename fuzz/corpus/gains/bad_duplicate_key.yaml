controller:
  type: fstsmc
  m: 3
  m: 4
