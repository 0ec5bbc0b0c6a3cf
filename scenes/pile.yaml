# A square sheet dropped onto a ball that lies on the ground: it drapes over the ball, its
# sides reach the ground and fold onto themselves. self_collision keeps the layers apart, so
# that the cloth never passes through itself; run it with
# `--set self_collision.enabled=false` to see the folds go through each other.
weft: 1
name: Pile on a ball
description: A sheet dropped on a ball on the ground, folding onto itself (self-collision)
cloth:
  grid: {rows: 48, cols: 48, width: 2.0, height: 2.0, origin: [-1, 1, -1], plane: xz}
  mass: 0.8
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 500, damping: 0.05}
    bend: {stiffness: 50, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 1.0}
forces:
  - {type: springs}
  - {type: gravity}
colliders:
  - {type: sphere, center: [0, 0.3, 0], radius: 0.3, response: contact, mu: 0.4, thickness: 0.01}
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.6}
  - {type: self_collision}
