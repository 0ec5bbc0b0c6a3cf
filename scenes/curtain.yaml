# The report's figure 1: a curtain hanging from its two top corners under gravity.
weft: 1
name: Curtain
cloth:
  grid: {rows: 32, cols: 32, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
  springs:
    structural: {stiffness: 1000, damping: 0.5}
    shear: {stiffness: 500, damping: 0.5}
    bend: {stiffness: 50, damping: 0.1}
integrator: {type: semi_implicit_euler, dt: 0.00025, viscosity: 0.9998}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, select: top_corners}
