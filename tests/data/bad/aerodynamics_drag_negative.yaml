# A negative drag coefficient, which would pull the cloth into the wind.
# expect: aerodynamics.drag_coefficient: value -0.5 is out of range: [0, 1000]
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: aerodynamics, drag_coefficient: -0.5}
