# No `weft: 1` line.
# expect: missing `weft: 1`
# line: 4
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
