# A key indented one space deeper than its siblings.
# expect: end of map not found
# expect: check the indentation
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
   mass: 1.0
integrator: {type: semi_implicit_euler, dt: 0.001}
