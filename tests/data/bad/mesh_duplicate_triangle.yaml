# The same triangle twice (once reversed): the copy is dropped with a note.
# expect: duplicate_triangle.obj': dropped 1 triangle that repeat
# line: 8
# outcome: warning
# result: 4 particles, 6 springs, 2 triangles
weft: 1
cloth:
  mesh: meshes/duplicate_triangle.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
