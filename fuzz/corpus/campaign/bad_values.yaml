campaign:
  name: bad
  base: { scenario: paper-s1 }
  samples: 0
  seed: -1
  vary: { eta0[9]: { uniform: [1, 0] } }
