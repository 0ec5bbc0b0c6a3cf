# Far too stiff for its time step: explicit Euler diverges within a few hundred steps.
weft: 1
name: Exploding
cloth:
  grid: {rows: 4, cols: 4, width: 1.0, height: 1.0}
  mass: 0.01
  springs:
    structural: {stiffness: 1000000, damping: 0}
    shear: false
    bend: false
integrator: {type: explicit_euler, dt: 0.01}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, vertices: [0]}
