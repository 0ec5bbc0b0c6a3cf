# A negative spring stiffness.
# expect: cloth.springs.structural.stiffness is -5; expected a number >= 0
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    structural: {stiffness: -5}
integrator: {type: semi_implicit_euler, dt: 0.001}
