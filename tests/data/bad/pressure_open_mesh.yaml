# Pressure on an open cloth (a grid, whose border edges each have one triangle): there is no
# inside for the gas (found when the component attaches).
# expect: pressure: the cloth is not a closed surface: 12 edges border a single triangle
# expect: pressure needs a closed mesh
# line: 11
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: pressure, pressure: 200}
