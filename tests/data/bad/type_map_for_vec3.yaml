# A map where a vector [x, y, z] belongs.
# expect: gravity.g: expected three numbers [x, y, z], got a map
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity, g: {y: -9.81}}
