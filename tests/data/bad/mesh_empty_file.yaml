# An empty mesh file (0 bytes).
# expect: empty.obj' is empty (0 bytes)
# line: 6
weft: 1
cloth:
  mesh: meshes/empty.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
