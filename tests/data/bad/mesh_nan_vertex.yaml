# A mesh with a vertex that is not a number.
# expect: nan_vertex.obj
# expect: vertex 2 of mesh
# expect: is not finite
# line: 8
weft: 1
cloth:
  mesh: meshes/nan_vertex.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
