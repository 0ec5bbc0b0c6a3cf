# A fractional number of substeps.
# expect: semi_implicit_euler.substeps: 2.5 is not an integer
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, substeps: 2.5}
