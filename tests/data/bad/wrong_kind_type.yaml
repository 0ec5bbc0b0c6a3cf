# A collider type in the list of forces.
# expect: 'sphere' is a collider, not a force
# expect: valid force types: 
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: sphere}
