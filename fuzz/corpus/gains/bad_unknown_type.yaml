controller:
  type: lqr
