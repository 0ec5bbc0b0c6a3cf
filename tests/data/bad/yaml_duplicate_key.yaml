# The same key twice in one map.
# expect: key 'integrator' appears twice
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
integrator: {type: explicit_euler}
