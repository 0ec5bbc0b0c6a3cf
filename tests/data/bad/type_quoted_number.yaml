# A quoted number is a string, not a number.
# expect: semi_implicit_euler.dt: expected a number, got the string "0.001"
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: "0.001"}
