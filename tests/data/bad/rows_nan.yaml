# A grid of NaN rows.
# expect: cloth.grid.rows: expected an integer, got '.nan'
# line: 6
weft: 1
cloth:
  grid: {rows: .nan, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
