name: x
angle_unit: grad
