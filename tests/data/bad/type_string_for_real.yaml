# A word where a number belongs.
# expect: cloth.mass: expected a number, got 'heavy'
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  mass: heavy
integrator: {type: semi_implicit_euler, dt: 0.001}
