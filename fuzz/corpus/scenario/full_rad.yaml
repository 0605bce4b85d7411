name: every-key
description: all keys, radians
angle_unit: rad
reference:
  kind: helix
  center: [1, 2, 3, 0, 0.1, 0.2]
  radius: 0
  omega: 0
  descent_rate: 0
current: {offset: [0.1, 0, 0, 0, 0, 0], amplitude: [0.05, 0, 0, 0, 0, 0], frequency: [0.2, 0, 0, 0, 0, 0],
          phase: [0, 0, 0, 0, 0, 0], phase2: [0.5, 0, 0, 0, 0, 0], product: true}
disturbance: {offset: [0, 0, 0, 0, 0, 0], amplitude: [10, 10, 10, 1, 1, 1], frequency: [1, 1, 1, 1, 1, 1]}
noise_sigma: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
eta0: [0, 0, 0, 0, 1.5, 0]
v_r0: [0, 0, 0, 0, 0, 0]
t_end: 10
dt: 0.01
observer_substeps: 1
controller: pid
observer: none
