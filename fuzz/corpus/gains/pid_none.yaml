controller: {type: pid, kp: [10, 10, 10, 5, 5, 5], ki: [0.1, 0.1, 0.1, 0, 0, 0], kd: [2, 2, 2, 1, 1, 1]}
observer: {type: none}
