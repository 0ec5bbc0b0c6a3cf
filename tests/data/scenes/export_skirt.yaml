# The skirt of tests/data/skirt_groups.obj held by its top corners, named by the file's own
# vertex numbers (3 and 0), falling onto a sphere that moves along x (a track), for the
# export tests.
weft: 1
name: Export skirt
cloth:
  mesh: ../skirt_groups.obj
  mass: 0.2
  springs:
    structural: {stiffness: 20, damping: 0.1}
    shear: {stiffness: 10, damping: 0.1}
    bend: {stiffness: 1, damping: 0.05}
integrator: {type: semi_implicit_euler, dt: 0.001, viscosity: 0.999}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
colliders:
  - {type: sphere, name: ball, center: [1, -3, 0.5], radius: 0.5}
  - {type: plane, name: floor, point: [0, -4, 0], normal: [0, 1, 0]}
constraints:
  - {type: pins, vertices: [3, 0]}
tracks:
  - {param: ball.center, keys: [[0, [1, -3, 0.5]], [0.2, [1.5, -3, 0.5]]]}
