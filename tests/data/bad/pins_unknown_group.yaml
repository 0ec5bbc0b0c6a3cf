# Pins on a group the mesh file does not have (it has `left` and `right`).
# expect: pins.group: the cloth has no group 'waist' (its mesh file's groups: left, right)
# line: 9
weft: 1
cloth:
  mesh: meshes/two_objects.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, group: waist}
