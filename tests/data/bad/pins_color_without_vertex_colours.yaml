# Pins on a vertex colour, on a mesh file without vertex colours.
# expect: pins.color: no vertex has the colour (1, 0, 0): the cloth's mesh file has no vertex colours
# line: 9
weft: 1
cloth:
  mesh: meshes/square.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, color: [1, 0, 0]}
