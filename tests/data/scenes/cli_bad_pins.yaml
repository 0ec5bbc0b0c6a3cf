# Loads, but the pins name a vertex the 4 x 4 grid does not have: found when attaching.
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity}
constraints:
  - {type: pins, vertices: [0, 16]}
