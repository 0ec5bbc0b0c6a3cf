# A mesh collider whose file (no_faces.obj) is not a usable mesh (found when the collider attaches).
# expect: table.file
# expect: has no triangles
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: mesh, name: table, file: meshes/no_faces.obj}
