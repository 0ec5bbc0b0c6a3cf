# An infinite time step.
# expect: semi_implicit_euler.dt: value is inf, not a finite number
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: .inf}
