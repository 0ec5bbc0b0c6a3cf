# A pillow: two sheets 0.6 m x 0.4 m sewn along their edges (meshes/pillow.obj, a closed
# surface, sewn in a puffed shape), inflated by a fixed overpressure of 100 Pa and dropped
# onto the ground. The pressure force pushes every face out by p A n and keeps the pillow
# puffed; it squashes where it lands and springs back. 20 substeps rather than the usual 10:
# a pressure stretches the whole membrane at once, and xpbd's single iteration per substep
# spreads that tension slowly (at 10 substeps its seams stretch by 17 %, at 20 by 7 %).
weft: 1
name: Pillow
description: A closed pillow inflated by an overpressure, dropped onto the ground
cloth:
  mesh: meshes/pillow.obj
  mass: 0.3
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 500, damping: 0.05}
    bend: {stiffness: 5, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 20, damping_rate: 0.5}
forces:
  - {type: springs}
  - {type: gravity}
  - {type: pressure, model: overpressure, pressure: 100}
  - {type: aerodynamics}
colliders:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.5}
  - {type: self_collision, thickness: 0.003}
