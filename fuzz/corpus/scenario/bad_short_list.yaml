name: x
noise_sigma: [1, 2]
