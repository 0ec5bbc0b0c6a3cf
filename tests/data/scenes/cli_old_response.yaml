# A ground written with the old name of its response, `seed` (now `stop`): it loads as
# `stop`, with a warning at the collider's line.
weft: 1
name: Old response name
cloth:
  grid: {rows: 3, cols: 3, width: 1.0, height: 1.0, origin: [-0.5, 0, 0], plane: xy}
  mass: 0.1
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity}
colliders:
  - {type: plane, name: ground, point: [0, -1, 0], response: seed}
