# A grid of 1 row.
# expect: cloth.grid.rows is 1; a grid needs at least 2 rows
# line: 6
weft: 1
cloth:
  grid: {rows: 1, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
