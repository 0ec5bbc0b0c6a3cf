# A cloth held upright just above the ground and let go in a light breeze: it lands on its
# lower edge and folds over onto the ground, where contact friction keeps it from sliding.
# Stiff cloth (structural k = 1e5 N/m) on xpbd at 60 Hz; damping_rate 0.8 1/s is the report's
# viscosity, 0.9998 per step of 0.25 ms.
weft: 1
name: Cloth on the ground
description: A cloth let go just above the ground, landing on its edge and folding over
cloth:
  grid: {rows: 32, cols: 32, width: 1.5, height: 1.5, origin: [-0.75, 1.6, 0], plane: xy}
  mass: 0.5
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 500, damping: 0.05}
    bend: {stiffness: 50, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.8}
forces:
  - {type: springs}
  - {type: gravity}
  - {type: wind, force: [0, 0, 0.0002]}
  - {type: air_drag, coefficient: 0.002}
colliders:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.6, thickness: 0.005}
  - {type: self_collision}
