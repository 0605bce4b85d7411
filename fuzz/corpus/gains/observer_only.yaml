observer:
  type: eshsmo
  beta3: 12.5
