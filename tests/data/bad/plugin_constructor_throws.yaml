# A component whose constructor throws.
# expect: forces[0]: creating a 'fake_throwing_constructor'
# expect: weft_fake_failing.so
# expect: failed: its constructor threw: no licence for this force
# line: 12
# plugins: fake_failing
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: fake_throwing_constructor}
