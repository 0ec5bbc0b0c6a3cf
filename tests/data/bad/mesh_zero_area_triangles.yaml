# Two zero-area triangles among real ones: dropped with a note.
# expect: zero_area.obj': dropped 2 triangles of 4 with no area
# line: 8
# outcome: warning
# result: 4 particles, 6 springs, 2 triangles
weft: 1
cloth:
  mesh: meshes/zero_area.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
