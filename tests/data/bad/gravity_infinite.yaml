# An infinite gravity vector component.
# expect: gravity.g: component 1 is -inf, not a finite number
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity, g: [0, -.inf, 0]}
