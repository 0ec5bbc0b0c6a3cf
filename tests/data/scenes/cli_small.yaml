weft: 1
name: Small curtain
cloth:
  grid: {rows: 6, cols: 5, width: 1.0, height: 1.0, origin: [-0.5, 0, 0], plane: xy}
  mass: 0.1
  springs:
    structural: {stiffness: 200, damping: 0.1}
    shear: {stiffness: 100, damping: 0.1}
    bend: {stiffness: 10, damping: 0.05}
integrator: {type: semi_implicit_euler, dt: 0.001, viscosity: 0.999}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, vertices: [0, 4]}
