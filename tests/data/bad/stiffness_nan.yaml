# A NaN spring stiffness.
# expect: cloth.springs.shear.stiffness is nan; expected a finite number
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    shear: {stiffness: .nan}
integrator: {type: semi_implicit_euler, dt: 0.001}
