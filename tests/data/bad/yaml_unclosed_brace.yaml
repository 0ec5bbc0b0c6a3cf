# A '{' that is never closed (reported where it opens).
# expect: this '{' is never closed by a '}'
# line: 5
weft: 1
cloth: {grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
