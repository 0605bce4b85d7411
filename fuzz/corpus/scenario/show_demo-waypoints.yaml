# uuvsmc scenario (docs/scenarios.md); angles in rad, lengths in m, times in s
name: "demo-waypoints"
description: "five waypoints at 0.3 m/s, yaw along the path (quintic segments, Catmull-Rom velocities)"
angle_unit: rad
reference: {kind: waypoints, waypoints: [[0, 0, 1], [10, 0, 1], [15, 5, 2], [10, 10, 2], [0, 10, 1]], speed: 0.3, heading: path}
current: {offset: [0, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0], phase2: [0, 0, 0, 0, 0, 0], product: false}
disturbance: {offset: [0, 0, 0, 0, 0, 0], amplitude: [0, 0, 0, 0, 0, 0], frequency: [0, 0, 0, 0, 0, 0], phase: [0, 0, 0, 0, 0, 0], phase2: [0, 0, 0, 0, 0, 0], product: false}
noise_sigma: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
eta0: [-0.5, -0.5, 0.5, 0, 0, 0]
v_r0: [0, 0, 0, 0, 0, 0]
t_end: 130
dt: 0.001
observer_substeps: 1
controller: fstsmc
observer: none
