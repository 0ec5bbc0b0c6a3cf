# The report's figure 1: a curtain hanging from its two top corners under gravity.
# Stiff cloth (structural k = 1e5 N/m) on xpbd at 60 Hz; damping_rate 0.8 1/s is the report's
# viscosity, 0.9998 per step of 0.25 ms.
weft: 1
name: Curtain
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
constraints:
  - {type: pins, select: top_corners}
