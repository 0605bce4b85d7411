controller:
  type: stismc
  variant: ism
  lambda: [1, 1, 1, 1, 1, 1]
  C: [1, 1, 1, 1, 1, 1]
  k1: [2, 2, 2, 2, 2, 2]
  k2: [1.5, 1.5, 1.5, 1.5, 1.5, 1.5]
  vf_dot_mode: literal
observer:
  type: ffteso
  lambda1: 5
  lambda2: 6
  k1: 2
  k2: 3
  alpha: 0.5
