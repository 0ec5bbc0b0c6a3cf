# A square cloth dropped onto a sphere: it drapes over it and slides into folds.
# Stiff cloth (structural k = 1e5 N/m) on xpbd at 60 Hz; damping_rate 1 1/s is the report's
# viscosity, 0.9998 per step of 0.2 ms.
weft: 1
name: Drape over a sphere
description: A square cloth dropped onto a sphere, draping into folds
cloth:
  grid: {rows: 40, cols: 40, width: 2.0, height: 2.0, origin: [-1, 0.3, -1], plane: xz}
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
  - {type: sphere, center: [0, -0.6, 0], radius: 0.6, response: contact, mu: 0.4, thickness: 0.01}
  - {type: plane, point: [0, -1.2, 0], normal: [0, 1, 0], response: contact, mu: 0.6}
  - {type: self_collision}
