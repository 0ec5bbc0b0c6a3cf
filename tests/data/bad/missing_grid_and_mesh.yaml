# A cloth with neither grid nor mesh.
# expect: cloth needs either `grid: {rows, cols, ...}` or `mesh: FILE`
# line: 5
weft: 1
cloth:
  mass: 1.0
integrator: {type: semi_implicit_euler, dt: 0.001}
