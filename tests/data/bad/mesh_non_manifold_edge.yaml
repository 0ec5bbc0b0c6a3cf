# Three triangles on one edge: loads, with a note.
# expect: non_manifold.obj': 1 edge shared by more than two triangles (non-manifold)
# line: 8
# outcome: warning
# result: 5 particles, 7 springs, 3 triangles
weft: 1
cloth:
  mesh: meshes/non_manifold.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
