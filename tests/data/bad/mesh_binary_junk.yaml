# Binary bytes named .obj.
# expect: junk.obj' has no triangles
# line: 6
weft: 1
cloth:
  mesh: meshes/junk.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
