# The campaign of the mpi test campaign_mpi_hash (tests/mpi/CMakeLists.txt): 12 samples × 2 sweep points of
# paper-s1 (2 s, RK4) with every kind of field, run with 1 thread and on 2 MPI ranks.
campaign:
  name: mpi-smoke
  base: { scenario: paper-s1, controller: fstsmc, observer: eshsmo, integrator: rk4, t_end: 2 }
  samples: 12
  seed: 11
  vary:
    plant.added_mass: { relative_uniform: 0.3 }
    plant.mass: { uniform: [0.7, 1.3] }
    current.offset[0]: { uniform: [-0.3, 0.3] }
    eta0[5]: { uniform: [-30, 30] }
    gains.observer.beta1: { relative_normal: 0.1 }
    noise.seed: per_sample
  sweep:
    gains.controller.K1: { log_grid: [0.5, 2, 2] }
  record: [rmse, convergence_time, saturation_fraction, chattering, energy, status, bound_ok, envelope]
