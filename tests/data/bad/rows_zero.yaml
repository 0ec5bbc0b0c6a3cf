# A grid of 0 rows.
# expect: cloth.grid.rows is 0; a grid needs at least 2 rows
# line: 6
weft: 1
cloth:
  grid: {rows: 0, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
