# A negative mass per vertex.
# expect: cloth.vertex_mass is -0.01; expected a number > 0
# line: 7
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  vertex_mass: -0.01
integrator: {type: semi_implicit_euler, dt: 0.001}
