# A track of a parameter that is neither real nor vec3.
# expect: only a real or vec3 parameter can be keyframed
# expect: response is enum
# line: 11
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: sphere, name: ball, radius: 0.5}
tracks: [{param: ball.response, keys: [[0, stop]]}]
