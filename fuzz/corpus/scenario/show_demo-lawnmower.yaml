# uuvsmc scenario (docs/scenarios.md); angles in rad, lengths in m, times in s
name: "demo-lawnmower"
description: "survey: 3 rows of 10 m, 3 m apart, at 2 m depth, 0.4 m/s, turns of radius 1.5 m"
angle_unit: rad
reference: {kind: lawnmower, origin: [0, 0], heading: 0, row_length: 10, spacing: 3, rows: 3, depth: 2, speed: 0.4, turn_radius: 1.5}
current: {offset: [0, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0], phase2: [0, 0, 0, 0, 0, 0], product: false}
disturbance: {offset: [0, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0], phase2: [0, 0, 0, 0, 0, 0], product: false}
noise_sigma: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
eta0: [-0.5, -0.5, 1.5, 0, 0, 0]
v_r0: [0, 0, 0, 0, 0, 0]
t_end: 110
dt: 0.001
observer_substeps: 1
controller: fstsmc
observer: none
