# A force without its type.
# expect: forces[0] has no `type`
# expect: valid force types: 
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {g: [0, -9.81, 0]}
