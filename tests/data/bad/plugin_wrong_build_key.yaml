# A plugin built by another compiler.
# expect: unknown force type 'fake_force'
# expect: weft_fake_wrong_build_key.so (build key mismatch
# line: 11
# plugins: fake_wrong_build_key
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: fake_force}
