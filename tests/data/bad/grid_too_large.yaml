# A grid of 2000000 x 2000000 vertices: more than a cloth can index.
# expect: cloth.grid: 2000000 x 2000000 = 4000000000000 vertices are more than a cloth can index
# expect: would need about
# expect: PiB of memory
# line: 8
weft: 1
cloth:
  grid: {rows: 2000000, cols: 2000000}
integrator: {type: semi_implicit_euler, dt: 0.001}
