# uuvsmc scenario (docs/scenarios.md); angles in rad, lengths in m, times in s
name: "demo-line"
description: "line from (0, 0, 1) m to (10, 5, 3) m at 0.3 m/s mean, yaw toward the end (minimum-jerk)"
angle_unit: rad
reference: {kind: line, start: [0, 0, 1, 0, 0, 0], end: [10, 5, 3, 0, 0, 0.4636476090008061], speed: 0.3}
current: {offset: [0, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0], phase2: [0, 0, 0, 0, 0, 0], product: false}
disturbance: {offset: [0, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0], phase2: [0, 0, 0, 0, 0, 0], product: false}
noise_sigma: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
eta0: [-0.5, 0.5, 0.5, 0, 0, 0.08726646259971647]
v_r0: [0, 0, 0, 0, 0, 0]
t_end: 60
dt: 0.001
observer_substeps: 1
controller: fstsmc
observer: none
