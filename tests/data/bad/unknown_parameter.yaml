# A parameter the component does not have.
# expect: gravity has no parameter 'strength'
# expect: its parameters are g
# line: 10
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity, strength: 2}
