# A zero area density.
# expect: cloth.density is 0; expected a number > 0
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  density: 0
integrator: {type: semi_implicit_euler, dt: 0.001}
