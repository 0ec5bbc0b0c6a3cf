# A pin on a vertex the 4 x 4 grid does not have (found when attaching).
# expect: pins.vertices: vertex 16 is out of range: the cloth has 16 particles (0 to 15)
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, vertices: [0, 16]}
