# A force that throws from addForces at step 3.
# expect: step 3 (t = 0.003 s): force fake_throwing_force threw in addForces: the fake widget jammed
# outcome: run_fails
# plugins: fake_failing
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity}
  - {type: fake_throwing_force, at_step: 3}
