name: x
t_end: 1
dt: 0.3
