base: nope
name: x
