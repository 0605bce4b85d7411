campaign:
  name: sweep
  base: { scenario: paper-s2, integrator: rk4, t_end: 1 }
  samples: 2
  seed: 3
  vary:
    gains.observer.beta1: { normal: { mean: 2, std: 0.1 } }
    v_r0[3]: { log_uniform: [0.1, 1] }
    noise.seed: per_sample
  sweep:
    gains.controller.K1: { grid: [0.5, 2, 3] }
    eta0[0]: { latin_hypercube: [-1, 1, 4] }
    current.amplitude[1]: { latin_hypercube: [0, 0.2, 4] }
    disturbance.phase[2]: { list: [0, 1.5] }
  record: [status, rmse, energy, current_rmse, bound_ok]
