# A collider of thickness 0 (found when the collider attaches to the cloth).
# expect: plane.thickness
# expect: expected a distance greater than 0 m
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: plane, point: [0, -1, 0], thickness: 0}
