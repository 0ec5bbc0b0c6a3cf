# A grid of -3 columns.
# expect: cloth.grid.cols is -3; a grid needs at least 2 cols
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: -3}
integrator: {type: semi_implicit_euler, dt: 0.001}
