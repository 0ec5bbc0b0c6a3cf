# A negative number of substeps.
# expect: semi_implicit_euler.substeps: value -2 is out of range: [1, 1000]
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, substeps: -2}
