# A grid of infinitely many columns.
# expect: cloth.grid.cols: expected an integer, got '.inf'
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: .inf}
integrator: {type: semi_implicit_euler, dt: 0.001}
