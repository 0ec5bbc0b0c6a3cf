# A grid -2 m wide.
# expect: cloth.grid.width is -2; expected a number > 0
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: 4, width: -2}
integrator: {type: semi_implicit_euler, dt: 0.001}
