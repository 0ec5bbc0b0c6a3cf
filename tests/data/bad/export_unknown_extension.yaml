# An export path whose extension names no format Weft writes.
# expect: cannot export to '
# expect: skirt.abc': unknown format '.abc'; give a folder (OBJ per frame) or a file ending in .pc2, .mdd, .glb, .gltf or .usda
# outcome: export_refused
# export: skirt.abc
weft: 1
cloth:
  mesh: meshes/square.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
