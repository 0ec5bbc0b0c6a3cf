# A force that writes NaN into particle 5 at step 4.
# expect: step 4 (t = 0.004 s): force fake_nan_force made the force on particle 5 non-finite: (nan, 
# outcome: run_fails
# plugins: fake_failing
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity}
  - {type: fake_nan_force, at_step: 4, particle: 5}
