# Vertices and no face.
# expect: no_faces.obj' has no triangles (a cloth needs faces)
# line: 6
weft: 1
cloth:
  mesh: meshes/no_faces.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
