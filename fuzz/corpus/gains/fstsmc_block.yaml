# FSTSMC gains, block style, every key
controller:
  type: fstsmc
  m: 3
  C: [1, 1, 1, 1, 1, 1]
  K1: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
  K2: [0.01, 0.01, 0.01, 100, 100, 100]
  K3: [0.001, 0.001, 0.001, 0.001, 0.001, 0.001]
  K4: [0.001, 0.001, 0.001, 0.001, 0.001, 0.001]
  vf_dot_mode: filtered
  vf_dot_filter_time_constant: 0.05
observer:
  type: eshsmo
  l1: 10
  l2: 1
  beta1: 2
  beta2: 20
  beta3: 10
