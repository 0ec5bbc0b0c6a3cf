# A negative time step.
# expect: semi_implicit_euler.dt: value -0.001 is out of range: [1e-07, 0.1]
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: -0.001}
