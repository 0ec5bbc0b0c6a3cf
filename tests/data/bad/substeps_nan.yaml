# NaN substeps.
# expect: semi_implicit_euler.substeps: nan is not an integer
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, substeps: .nan}
