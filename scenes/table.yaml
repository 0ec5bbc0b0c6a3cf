# A tablecloth draped over a table: a 1.6 m square cloth dropped from just above a table whose
# top is 1 m square (meshes/table.obj, five closed boxes, the legs going into the top), on a
# floor. The cloth settles on the top, 5 mm above it and 5 mm off the top's edges and corners,
# and its overhang falls into folds at the corners. Stiff cloth on xpbd at 60 Hz.
weft: 1
name: Tablecloth on a table
description: A tablecloth dropped onto a table, falling into folds at the corners
cloth:
  grid: {rows: 40, cols: 40, width: 1.6, height: 1.6, origin: [-0.8, 0.85, -0.8], plane: xz}
  mass: 0.4
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 500, damping: 0.05}
    bend: {stiffness: 5, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 1.0}
forces:
  - {type: springs}
  - {type: gravity}
# The cloth's own layers first, then the solids: the last word on a particle is the table's,
# so that a push between layers never leaves it inside the table.
colliders:
  - {type: mesh, name: table, file: meshes/table.obj, mu: 0.5}
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 1, 0], mu: 0.6}
  - {type: self_collision}
