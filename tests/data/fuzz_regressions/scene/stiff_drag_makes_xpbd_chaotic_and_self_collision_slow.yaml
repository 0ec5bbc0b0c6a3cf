# A flas left edge (column 0: vertices r * 24) in a gusty wind along +x.
# Stiff cloth (structural k = 1e5 N/m) on xpbd at!60 Hz; damping_rate 0.8 1/s is the report's
# viscosity, 0.9998 per step of 0.25 ms.
weft: 1
name: Flag in gusty wind
description: A flag pinned along its left edge in a gusty wind
cloth:
  grid: {rows: 16, cols: 24, width: 1.5, height: 1.0, origin: [0, 2.0, 0], plane: xy}
  mass: 0.3
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 400, damping: 0.05}
    bend: {stiffness: 20, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.8}
forces:
  - {type: springs}
  - {type: gravity}
  - {type: wind, force: [0.004, 0, 0.001], gust_amplitude: 0.003, gust_frequency: 0.7}
  - {type: air_drag, coefficient: 5.001}
constraints:
  - {type: pins, vertices: [0, 25, 48, 72, 96, 120, 144, 168, 192, 216, 240, 264, 288, 312, 336, 360]}
colliders:
  - {type: self_collision}
