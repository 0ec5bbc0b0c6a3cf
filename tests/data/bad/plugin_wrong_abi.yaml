# A plugin built for another ABI version.
# expect: unknown force type 'fake_force'
# expect: weft_fake_wrong_abi.so (ABI mismatch: plugin ABI version 43
# line: 11
# plugins: fake_wrong_abi
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: fake_force}
