# The scene fuzzer's seed with a mesh cloth: the fuzzer names its scene inside tests/data, so
# square_2x2.obj there is the mesh; the other files of tests/data are a mutation away.
weft: 1
name: Mesh seed
cloth:
  mesh: square_2x2.obj
  density: 0.2
  springs:
    structural: {stiffness: 1000, damping: 0.5}
    list: [[0, 8, 100, 2.8]]
integrator: {type: semi_implicit_euler, dt: 0.001, substeps: 2}
forces:
  - {type: springs}
  - {type: gravity}
  - {type: air_drag, coefficient: 0.1}
colliders:
  - {type: sphere, center: [1, 1, -1], radius: 0.5, response: contact}
constraints:
  - {type: pins, vertices: [0, 2]}
  - {type: stretch_limit}
  - {type: tearing, ratio: 2}
events:
  - {at: 0, do: pins.move, args: {vertex: 0, offset: [0, 0.1, 0], duration: 0.001}}
  - {at: 0.001, do: pins.release}
