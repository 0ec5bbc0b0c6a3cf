# A 64 x 64 curtain on xpbd with many substeps: every single step takes longer than a frame
# of the editor (16 ms), so the worker never sleeps between its batches. For the editor tests.
weft: 1
name: Slow steps
cloth:
  grid: {rows: 64, cols: 64, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
  springs:
    structural: {stiffness: 1000, damping: 0.005}
    shear: {stiffness: 500, damping: 0.005}
    bend: {stiffness: 50, damping: 0.001}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 100}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, select: top_corners}
