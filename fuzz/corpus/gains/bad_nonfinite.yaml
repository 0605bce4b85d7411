controller:
  type: fstsmc
  m: nan
  K1: [inf, 1, 1, 1, 1, 1]
