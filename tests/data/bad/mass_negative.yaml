# A negative total mass.
# expect: cloth.mass is -1; expected a number > 0
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  mass: -1.0
integrator: {type: semi_implicit_euler, dt: 0.001}
