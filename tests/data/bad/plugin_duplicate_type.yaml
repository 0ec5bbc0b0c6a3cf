# A plugin declaring a type another plugin has (nothing of it is registered).
# expect: unknown collider type 'fake_other_floor'
# expect: (duplicate type: type 'fake_force' is already provided by
# expect: weft_fake_good.so
# line: 12
# plugins: fake_good, fake_duplicate
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
colliders:
  - {type: fake_other_floor}
