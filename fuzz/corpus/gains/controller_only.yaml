controller:
  type: fstsmc
  K2: [1e-3, 2.5e+2, -0, 1, 1, 1]
