base: paper-s1
name: s1-short
t_end: 30
eta0: [-2, 6, 0.5, 0, 0, 10]        # m, m, m, deg, deg, deg
reference: { kind: helix, center: [0, 0, 0, 0, 0, 0], radius: 5, omega: 0.05, descent_rate: 0.05 }
current:   { offset: [0.1, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0] }
disturbance: { amplitude: [100, 0, 0, 0, 0, 0], frequency: [0.1, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0] }
noise_sigma: [0.01, 0.01, 0.01, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 0.1, 0.1, 0.1]
dt: 0.001
observer_substeps: 10
controller: fstsmc
observer: eshsmo
