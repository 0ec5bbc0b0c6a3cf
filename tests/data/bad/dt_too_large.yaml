# A time step above the integrator's bound.
# expect: semi_implicit_euler.dt: value 1 is out of range: [1e-07, 0.1]
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 1}
