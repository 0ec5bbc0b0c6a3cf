# A negative lift coefficient.
# expect: aerodynamics.lift_coefficient: value -1 is out of range: [0, 1000]
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - type: aerodynamics
    lift_coefficient: -1
