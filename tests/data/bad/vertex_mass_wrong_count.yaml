# A per-vertex mass list shorter than the grid.
# expect: cloth.vertex_mass lists 3 masses; the grid has 16 vertices
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  vertex_mass: [0.1, 0.1, 0.1]
integrator: {type: semi_implicit_euler, dt: 0.001}
