# An event that pins a vertex the cloth does not have, at 0.002 s.
# expect: step 2 (t = 0.002 s): the event at 0.002
# expect: s (pins.pin) failed: pins.pin: vertex 99
# outcome: run_fails
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
constraints:
  - {type: pins, vertices: [0]}
events:
  - {at: 0.002, do: pins.pin, args: {vertex: 99}}
