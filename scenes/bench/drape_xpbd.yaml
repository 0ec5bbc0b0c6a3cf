# weft bench preset for xpbd (see README.md). `weft bench` replaces the grid by drape-N's
# (N x N, 2 m x 2 m, plane xz, origin 0), the mass by 1 kg in all and the pins by vertices 0
# and N - 1; everything else runs as written, at every N.
weft: 1
name: drape (XPBD)
cloth:
  grid: {rows: 64, cols: 64, width: 2.0, height: 2.0, origin: [0, 0, 0], plane: xz}
  mass: 1.0
  springs:
    structural: {stiffness: 1000000, damping: 0.5}
    shear: {stiffness: 1000, damping: 0.5}
    bend: {stiffness: 2000, damping: 1}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 8, iterations: 1, damping_rate: 0.5, tethers: true}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, vertices: [0, 63]}
