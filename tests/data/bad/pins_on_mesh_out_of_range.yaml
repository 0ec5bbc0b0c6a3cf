# A pin beyond the vertex count of a mesh (9 vertices).
# expect: pins.vertices: vertex 9 is out of range: the cloth has 9 particles (0 to 8)
# line: 9
weft: 1
cloth:
  mesh: meshes/square.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, vertices: [9]}
