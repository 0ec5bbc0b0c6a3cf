# A track of a parameter the component does not have.
# expect: ball has no parameter 'centre'
# line: 12
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, name: ball, radius: 0.5}
tracks:
  - {param: ball.center, keys: [[0, [0, 0, 0]]]}
  - {param: ball.centre, keys: [[0, [0, 0, 0]]]}
