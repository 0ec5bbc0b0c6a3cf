# A shared library without weft_plugin_entry.
# expect: unknown force type 'fake_force'
# expect: weft_not_a_plugin.so (not a plugin: no weft_plugin_entry entry point
# line: 11
# plugins: not_a_plugin
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: fake_force}
