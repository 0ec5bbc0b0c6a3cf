# An infinite total mass.
# expect: cloth.mass is inf; expected a finite number
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  mass: .inf
integrator: {type: semi_implicit_euler, dt: 0.001}
