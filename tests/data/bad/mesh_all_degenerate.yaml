# Only triangles without area: nothing to simulate.
# expect: all_degenerate.obj' has no triangle with an area: its 2 triangles are degenerate
# line: 6
weft: 1
cloth:
  mesh: meshes/all_degenerate.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
