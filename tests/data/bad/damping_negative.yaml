# A negative spring damping.
# expect: cloth.springs.structural.damping is -0.5; expected a number >= 0
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    structural: {damping: -0.5}
integrator: {type: semi_implicit_euler, dt: 0.001}
