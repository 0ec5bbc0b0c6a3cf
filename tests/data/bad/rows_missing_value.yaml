# A grid whose rows key has no value.
# expect: cloth.grid.rows: expected an integer, got nothing
# line: 7
weft: 1
cloth:
  grid:
    rows:
    cols: 4
integrator: {type: semi_implicit_euler, dt: 0.001}
