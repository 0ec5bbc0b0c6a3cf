# An authored spring to a vertex the grid does not have.
# expect: cloth.springs.list[0].j is 16; expected a vertex index in [0, 15]
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    list:
      - [0, 16, 100, 0.5]
integrator: {type: semi_implicit_euler, dt: 0.001}
