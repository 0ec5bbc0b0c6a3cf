# weft bench preset for implicit_euler (see README.md). `weft bench` replaces the grid by
# drape-N's (N x N, 2 m x 2 m, plane xz, origin 0), the mass by 1 kg in all and the pins by
# vertices 0 and N - 1; everything else runs as written, at every N.
weft: 1
name: drape (implicit Euler)
cloth:
  grid: {rows: 64, cols: 64, width: 2.0, height: 2.0, origin: [0, 0, 0], plane: xz}
  mass: 1.0
  springs:
    structural: {stiffness: 100000, damping: 0.5}
    shear: {stiffness: 1000, damping: 0.5}
    bend: {stiffness: 50, damping: 0.1}
integrator: {type: implicit_euler, dt: 0.0166666666667, tolerance: 0.1, max_iterations: 200, damping_rate: 0.5}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, vertices: [0, 63]}
