# A text file named like a plugin library.
# expect: unknown force type 'fake_force'
# expect: plugin files that did not load
# expect: not_a_library.so (load error
# line: 12
# plugin_files: not_a_library.so
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: fake_force}
