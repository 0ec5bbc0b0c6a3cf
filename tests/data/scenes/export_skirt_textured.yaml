# The skirt of tests/data/skirt_groups.obj with a texture (a 2 x 2 PNG), for the glTF
# export's embedded image.
weft: 1
name: Export skirt textured
cloth:
  mesh: ../skirt_groups.obj
  texture: ../checker_2x2.png
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, vertices: [3, 0]}
