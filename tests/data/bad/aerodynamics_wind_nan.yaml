# A wind velocity with a NaN component.
# expect: aerodynamics.wind: component 2 is nan, not a finite number
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: aerodynamics, wind: [8, 0, .nan]}
