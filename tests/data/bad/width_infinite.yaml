# An infinitely wide grid.
# expect: cloth.grid.width is inf; expected a finite number
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: 4, width: .inf}
integrator: {type: semi_implicit_euler, dt: 0.001}
