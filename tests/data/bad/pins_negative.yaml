# A pin on vertex -1.
# expect: pins.vertices: element -1 is out of range: at least 0
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, vertices: [-1]}
