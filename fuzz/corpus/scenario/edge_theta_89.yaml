name: x
eta0: [0, 0, 0, 0, 89, 0]
