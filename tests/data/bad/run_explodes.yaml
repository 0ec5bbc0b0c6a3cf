# Springs far too stiff for explicit Euler at this step: the state blows up.
# expect: non-finite
# expect: particle 
# outcome: run_fails
weft: 1
cloth:
  grid: {rows: 4, cols: 4, width: 1.0, height: 1.0}
  mass: 0.01
  springs:
    structural: {stiffness: 1000000, damping: 0}
    shear: false
    bend: false
integrator: {type: explicit_euler, dt: 0.01}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, vertices: [0]}
