# A sphere of radius 0 (found when the collider attaches to the cloth).
# expect: sphere.radius
# expect: expected a radius greater than 0 m
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, radius: 0}
