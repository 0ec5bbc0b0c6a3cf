# A word where true or false belongs.
# expect: gravity.enabled: expected true or false, got 'maybe'
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity, enabled: maybe}
