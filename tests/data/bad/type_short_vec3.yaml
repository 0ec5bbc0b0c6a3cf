# Two numbers where a vector of three belongs.
# expect: gravity.g: expected three numbers [x, y, z], got a list of 2
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity, g: [0, -9.81]}
