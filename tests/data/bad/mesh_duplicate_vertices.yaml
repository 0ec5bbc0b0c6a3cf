# Every face with its own copies of its corners: welded, no warning.
# line: 7
# outcome: loads
# result: 4 particles, 6 springs, 2 triangles
weft: 1
cloth:
  mesh: meshes/duplicate_vertices.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
