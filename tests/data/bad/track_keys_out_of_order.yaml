# A track whose key times go back.
# expect: tracks[0].keys[2]
# expect: strictly increasing
# line: 13
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, name: ball, radius: 0.5}
tracks:
  - param: ball.center
    keys: [[0, [0, 0, 0]], [2, [0, 1, 0]], [1, [0, 2, 0]]]
