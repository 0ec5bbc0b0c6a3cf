# A ']' where a '}' belongs.
# expect: this ']' closes no '['
# expect: is still open
# line: 6
weft: 1
cloth: {grid: {rows: 4, cols: 4}]
integrator: {type: semi_implicit_euler, dt: 0.001}
