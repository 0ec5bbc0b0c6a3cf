# A mesh file that does not exist.
# expect: mesh file
# expect: no_such_flag.obj' does not exist
# line: 7
weft: 1
cloth:
  mesh: meshes/no_such_flag.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
