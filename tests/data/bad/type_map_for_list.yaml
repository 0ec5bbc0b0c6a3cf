# A map where the list of forces belongs.
# expect: forces: expected a list of components
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces: {type: gravity}
