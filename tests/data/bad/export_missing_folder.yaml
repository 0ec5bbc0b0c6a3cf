# An export file in a folder that does not exist (a mistyped path).
# expect: missing/skirt.pc2': the folder '
# expect: missing' does not exist
# outcome: export_refused
# export: missing/skirt.pc2
weft: 1
cloth:
  mesh: meshes/square.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
