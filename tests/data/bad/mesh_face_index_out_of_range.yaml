# A face naming a vertex the file does not have.
# expect: cannot read mesh file
# expect: bad_index.obj
# line: 7
weft: 1
cloth:
  mesh: meshes/bad_index.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
