# A list where one integer belongs.
# expect: cloth.grid.rows: expected an integer, got a list
# line: 6
weft: 1
cloth:
  grid: {rows: [4, 5], cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
