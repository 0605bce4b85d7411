name: x
dt: 5e-324
