weft: 1
name: Curtain
cloth:
  grid: {rows: 32, cols: 32, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  # or: mesh: meshes/flag.obj        (path relative to the scene file)
  mass: 1.0                          # total kg; or vertex_mass: 0.01 (each vertex)
  springs:
    structural: {stiffness: 1000, damping: 0.5}
    shear:      {stiffness: 500,  damping: 0.5}
    bend:       {stiffness: 50,   damping: 0.1}
integrator: {type: semi_implicit_euler, dt: 0.00025, viscosity: 0.9998}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
  - {type: wind, force: [0.002, 0, 0.0008]}   # newtons on each particle, as in the report
colliders:
  - {type: plane, point: [0, -10, 0], normal: [0, 1, 0]}
  - {type: sphere, center: [0, -3, 0], radius: 1.0}
constraints:
  - {type: pins, vertices: [0, 31]}
events:
  - {at: 2.0, do: pins.release}
