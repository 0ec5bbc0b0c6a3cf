# The mass key with no value.
# expect: cloth.mass: expected a number, got nothing
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  mass:
integrator: {type: semi_implicit_euler, dt: 0.001}
