# An event before the start.
# expect: events[0].at is -1; expected a number >= 0
# line: 11
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, vertices: [0]}
events:
  - {at: -1, do: pins.release}
