weft: 1
name: Two mistakes
cloth:
  grid: {rows: 4, cols: 4}
  mass: -1.0
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81]}
