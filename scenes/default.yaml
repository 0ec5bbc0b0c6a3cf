# The scene the README runs: the report's curtain in a light breeze, above the sphere and
# the report's ground (y = -10), released after three seconds.
# Stiff cloth (structural k = 1e5 N/m) on xpbd at 60 Hz; damping_rate 0.8 1/s is the report's
# viscosity, 0.9998 per step of 0.25 ms.
weft: 1
name: Curtain in the wind
description: The curtain in a light breeze, released at 3 s onto a sphere and the ground
cloth:
  grid: {rows: 32, cols: 32, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
  springs:
    structural: {stiffness: 100000, damping: 0.5}
    shear: {stiffness: 500, damping: 0.5}
    bend: {stiffness: 50, damping: 0.1}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.8}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
  - {type: wind, force: [0.002, 0, 0.0008], gust_amplitude: 0.001, gust_frequency: 0.5}
colliders:
  - {type: plane, point: [0, -10, 0], normal: [0, 1, 0], response: contact, mu: 0.5}
  - {type: sphere, center: [0, -4, 0.2], radius: 1.0, response: contact, mu: 0.3, thickness: 0.01}
  - {type: self_collision}
constraints:
  - {type: pins, select: top_corners}
events:
  - {at: 3.0, do: pins.release}
