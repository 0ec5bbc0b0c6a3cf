# An infinite spring stiffness.
# expect: cloth.springs.bend.stiffness is inf; expected a finite number
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    bend: {stiffness: .inf}
integrator: {type: semi_implicit_euler, dt: 0.001}
