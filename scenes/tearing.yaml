# The report's figure 2: the right pin is dragged away (the report's `m` + arrow keys, here
# as timed events) until the springs near it pass the tearing ratio and the cloth rips.
weft: 1
name: Tearing
cloth:
  grid: {rows: 24, cols: 24, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}
  mass: 1.0
  springs:
    structural: {stiffness: 600, damping: 0.4}
    shear: {stiffness: 300, damping: 0.4}
    bend: {stiffness: 20, damping: 0.05}
integrator: {type: semi_implicit_euler, dt: 0.00025, viscosity: 0.9998}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, select: top_corners}
  - {type: tearing, ratio: 1.4}
events:
  - {at: 0.5, do: pins.move, args: {vertex: 23, offset: [1.5, 0.5, 0], duration: 1.0}}
  - {at: 1.5, do: pins.move, args: {vertex: 23, offset: [1.5, 0, 0], duration: 1.0}}
