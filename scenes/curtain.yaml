# The report's figure 1: a curtain hanging from its two top corners under gravity, in a faint
# gust along z (at most 1.8 mN per particle, a fifth of its weight) so that it sways rather
# than hangs still.
# Stiff cloth (structural k = 1e5 N/m) on xpbd at 60 Hz; damping_rate 0.8 1/s is the report's
# viscosity, 0.9998 per step of 0.25 ms.
weft: 1
name: Curtain
description: A curtain hanging from its two top corners, swaying in a faint breeze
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
  - {type: wind, force: [0, 0, 0.0006], gust_amplitude: 0.0012, gust_frequency: 0.25}
constraints:
  - {type: pins, select: top_corners}
