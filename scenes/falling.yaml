# The report's figure 3: the curtain hangs, then at t = 1 s its pins get their mass back
# (the report's key `p`) and it falls onto the report's ground, y = -10, where the report's
# rule (`response: stop`) stops every particle that reaches it.
# xpbd at 60 Hz with the report's springs; damping_rate 0.8 1/s is the report's viscosity,
# 0.9998 per step of 0.25 ms.
weft: 1
name: Falling curtain
description: The curtain hangs, is released at 1 s and falls onto the ground
cloth:
  grid: {rows: 32, cols: 32, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.8}
forces:
  - {type: springs}
  - {type: gravity}
colliders:
  - {type: plane, point: [0, -10, 0], normal: [0, 1, 0], response: stop}
constraints:
  - {type: pins, select: top_corners}
events:
  - {at: 1.0, do: pins.release}
