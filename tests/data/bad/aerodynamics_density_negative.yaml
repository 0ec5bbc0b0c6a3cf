# A negative air density.
# expect: aerodynamics.density: value -1.2 is out of range: [0, 100000]
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: aerodynamics, density: -1.2, wind: [5, 0, 0]}
