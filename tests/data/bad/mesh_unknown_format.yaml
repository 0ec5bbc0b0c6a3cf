# A file no importer reads.
# expect: cannot read mesh file
# expect: notes.xyz
# line: 7
weft: 1
cloth:
  mesh: meshes/notes.xyz
integrator: {type: semi_implicit_euler, dt: 0.001}
