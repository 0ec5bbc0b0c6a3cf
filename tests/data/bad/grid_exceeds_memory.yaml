# A grid of 46000 x 46000 vertices: indexable, but about 875 GiB (refused before allocating).
# expect: cloth.grid: 46000 x 46000 = 2116000000 vertices would need about 875 GiB of memory (939480264132 bytes); this machine has
# line: 6
weft: 1
cloth:
  grid: {rows: 46000, cols: 46000}
integrator: {type: semi_implicit_euler, dt: 0.001}
