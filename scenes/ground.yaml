# A horizontal cloth dropped from 1 m onto the ground: contact with friction, so it lands,
# crumples a little and stays.
weft: 1
name: Cloth on the ground
cloth:
  grid: {rows: 32, cols: 32, width: 1.5, height: 1.5, origin: [-0.75, 1.0, -0.75], plane: xz}
  mass: 0.5
integrator: {type: semi_implicit_euler, dt: 0.00025, viscosity: 0.9998}
forces:
  - {type: springs}
  - {type: gravity}
  - {type: air_drag, coefficient: 0.002}
colliders:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.6, thickness: 0.005}
