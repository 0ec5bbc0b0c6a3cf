# A '[' closed by a '}'.
# expect: this '}' closes no '{'
# expect: the '[' at line 10, column 24 is still open
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity, g: [0, -9.81, 0}
