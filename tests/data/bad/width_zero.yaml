# A grid 0 m wide.
# expect: cloth.grid.width is 0; expected a number > 0
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: 4, width: 0}
integrator: {type: semi_implicit_euler, dt: 0.001}
