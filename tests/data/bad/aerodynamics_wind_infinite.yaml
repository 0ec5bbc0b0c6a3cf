# An infinite wind speed.
# expect: breeze.wind: component 0 is inf, not a finite number
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: aerodynamics, name: breeze, wind: [.inf, 0, 0]}
