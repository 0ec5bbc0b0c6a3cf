# A collider of negative thickness.
# expect: sphere.thickness
# expect: 0
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, radius: 0.5, thickness: -0.01}
