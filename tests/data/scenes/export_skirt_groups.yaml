# The skirt of tests/data/skirt_groups.obj pinned by its `waist` group and, apart, by its red
# vertices; at once the waist's pins rise 0.5 m in 0.1 s, the red ones stay. No gravity: only
# the pins' move pulls the cloth, so that what the pins hold is what moves with them.
weft: 1
name: Export skirt groups
cloth:
  mesh: ../skirt_groups.obj
  mass: 0.2
  springs:
    structural: {stiffness: 300, damping: 0.1}
    shear: {stiffness: 100, damping: 0.1}
    bend: {stiffness: 10, damping: 0.05}
integrator: {type: semi_implicit_euler, dt: 0.001, viscosity: 0.999}
forces:
  - {type: springs}
constraints:
  - {type: pins, name: waist_pins, group: waist}
events:
  - {at: 0.0, do: waist_pins.move, args: {offset: [0, 0.5, 0], duration: 0.1}}
