# A text file that is not OBJ.
# expect: cannot read mesh file
# expect: corrupt.obj
# line: 7
weft: 1
cloth:
  mesh: meshes/corrupt.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
