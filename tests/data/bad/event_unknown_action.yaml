# An event naming an action the component does not have.
# expect: pins has no action 'explode'; its actions are release, pin, unpin, move
# line: 11
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, vertices: [0]}
events:
  - {at: 1, do: pins.explode}
