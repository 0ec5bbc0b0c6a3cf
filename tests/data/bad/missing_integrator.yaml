# No integrator.
# expect: missing `integrator`
# line: 4
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
