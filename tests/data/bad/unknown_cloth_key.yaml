# A cloth key the format does not have.
# expect: unknown key 'colour' in cloth
# expect: valid keys: grid, mesh, mass, vertex_mass, density, springs, texture
# line: 8
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  colour: red
integrator: {type: semi_implicit_euler, dt: 0.001}
