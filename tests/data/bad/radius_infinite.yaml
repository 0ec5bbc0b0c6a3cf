# An infinite sphere radius.
# expect: sphere.radius: value is inf, not a finite number
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, radius: .inf}
