# A folder where the mesh file belongs.
# expect: meshes' does not exist or is not a regular file
# line: 6
weft: 1
cloth:
  mesh: meshes
integrator: {type: semi_implicit_euler, dt: 0.001}
