# A track key whose value the parameter refuses.
# expect: tracks[0].keys[1]
# expect: ball.radius
# line: 12
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, name: ball, radius: 0.5}
tracks:
  - {param: ball.radius, keys: [[0, 0.5], [1, -2]]}
