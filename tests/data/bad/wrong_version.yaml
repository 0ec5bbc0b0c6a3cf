# A format version this Weft does not read.
# expect: scene format version 7 is not supported
# line: 4
weft: 7
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
