controller:
  type: fstsmc
  K2: [1, 2, 3]
