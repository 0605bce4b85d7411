name: x
reference: {kind: spiral}
