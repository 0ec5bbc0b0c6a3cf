# The report's figure 2: the cloth hangs from its top row, held by two pin groups; the right
# group is dragged away (the report's `m` + arrow keys, here as timed events) until the
# springs between the groups pass the tearing ratio and the cloth rips from the top down.
# xpbd at 60 Hz without tethers: tethers would hold each half within reach of its own pins
# and split the cloth at once, where the springs should stretch and rip from the top.
weft: 1
name: Tearing
description: A curtain pulled apart at its top until it tears from the top down
cloth:
  grid: {rows: 24, cols: 24, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
  springs:
    structural: {stiffness: 600, damping: 0.2}
    shear: {stiffness: 300, damping: 0.2}
    bend: {stiffness: 20, damping: 0.05}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.8, tethers: false}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, name: left_pins, vertices: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]}
  - {type: pins, name: right_pins, vertices: [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}
  - {type: tearing, ratio: 1.4}
events:
  - {at: 0.5, do: right_pins.move, args: {vertex: -1, offset: [1.2, 0.4, 0], duration: 1.5}}
