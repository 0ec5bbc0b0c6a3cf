# A plugin whose registration throws.
# expect: unknown force type 'fake_force'
# expect: weft_fake_throwing.so (registration error: registration threw: out of widgets
# line: 11
# plugins: fake_throwing
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: fake_force}
