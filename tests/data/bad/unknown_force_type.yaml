# A force type no plugin provides.
# expect: unknown force type 'magnetism'
# expect: valid force types: 
# expect: gravity
# expect: springs
# expect: wind
# line: 13
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: magnetism}
