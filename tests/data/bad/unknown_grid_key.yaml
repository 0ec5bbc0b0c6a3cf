# A grid key the format does not have.
# expect: unknown key 'columns' in cloth.grid
# expect: valid keys: rows, cols, width, height, origin, plane
# line: 7
weft: 1
cloth:
  grid: {rows: 4, columns: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
