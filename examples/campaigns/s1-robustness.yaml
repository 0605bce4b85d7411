# Robustness of the paper's gains on scenario 1 (docs/campaigns.md): 1000 samples of paper-s1 (200 s at 1 kHz, RK4)
# under model mismatch (added mass, damping, rigid-body mass), a constant current and a random initial heading.
#   uuvsmc campaign examples/campaigns/s1-robustness.yaml --threads 2 --out out/s1-robustness
campaign:
  name: s1-robustness
  base: { scenario: paper-s1, vehicle: paper, controller: fstsmc, observer: none, gains: paper, integrator: rk4 }
  samples: 1000
  seed: 7
  vary:
    plant.mass: { relative_uniform: 0.1 }
    plant.added_mass: { relative_uniform: 0.3 }
    plant.linear_damping: { relative_normal: 0.2 }
    plant.quadratic_damping: { relative_normal: 0.2 }
    current.offset[0]: { uniform: [-0.1, 0.1] }
    current.offset[1]: { uniform: [-0.1, 0.1] }
    eta0[5]: { uniform: [-30, 30] }    # deg
  record: [rmse, convergence_time, saturation_fraction, chattering, energy, status, bound_ok, sliding_bound, envelope]
