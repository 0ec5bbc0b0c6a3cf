# An integrator type no plugin provides.
# expect: unknown integrator type 'runge_kutta_4'
# expect: valid integrator types: 
# expect: semi_implicit_euler
# expect: explicit_euler
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: runge_kutta_4}
