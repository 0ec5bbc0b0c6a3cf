# A flag on a pole in a turbulent 8 m/s wind along +x. The flag is pinned along its left
# edge (column 0: vertices r * 24) beside the pole, a mesh collider; the aerodynamics force
# pushes each triangle by the air it meets, with lift, so that the flag lifts off the pole,
# flutters and streams out downwind. The turbulence (curl noise, 15 % of the mean speed,
# eddies of 1.5 m) is carried along by the wind. The editor draws the air's velocity as
# arrows around the flag.
weft: 1
name: Flag on a pole
description: A flag on a pole streaming out in a turbulent 8 m/s wind (aerodynamics)
cloth:
  grid: {rows: 16, cols: 24, width: 1.5, height: 1.0, origin: [0, 2.1, 0], plane: xy}
  density: 0.2
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 400, damping: 0.05}
    bend: {stiffness: 20, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.2}
forces:
  - {type: springs}
  - {type: gravity}
  - type: aerodynamics
    drag_coefficient: 1.2
    lift_coefficient: 0.8
    wind: [8, 0, 0]
    turbulence: 0.15
    turbulence_length: 1.5
    turbulence_time: 2.0
    seed: 1
constraints:
  - {type: pins, vertices: [0, 24, 48, 72, 96, 120, 144, 168, 192, 216, 240, 264, 288, 312, 336, 360]}
colliders:
  - {type: mesh, name: pole, file: meshes/pole.obj, mu: 0.3}
  - {type: self_collision}
