# Turbulence without a length scale: eddies of no size.
# expect: aerodynamics.turbulence_length: value 0 is out of range: [0.001, 10000]
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: aerodynamics, wind: [5, 0, 0], turbulence: 0.2, turbulence_length: 0}
