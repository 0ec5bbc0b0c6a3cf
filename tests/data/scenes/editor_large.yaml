# A 128 x 128 curtain: heavier than real time for the seed integrator, for the editor tests.
weft: 1
name: Big curtain
cloth:
  grid: {rows: 128, cols: 128, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
  springs:
    structural: {stiffness: 1000, damping: 0.005}
    shear: {stiffness: 500, damping: 0.005}
    bend: {stiffness: 50, damping: 0.001}
integrator: {type: semi_implicit_euler, dt: 0.0001, viscosity: 0.9999}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, select: top_corners}
