# A grid NaN m high.
# expect: cloth.grid.height is nan; expected a finite number
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: 4, height: .nan}
integrator: {type: semi_implicit_euler, dt: 0.001}
