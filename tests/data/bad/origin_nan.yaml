# A grid whose origin is not finite.
# expect: cloth.grid.origin[1] is nan; expected a finite number
# line: 6
weft: 1
cloth:
  grid: {rows: 4, cols: 4, origin: [0, .nan, 0]}
integrator: {type: semi_implicit_euler, dt: 0.001}
