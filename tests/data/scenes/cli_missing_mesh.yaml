# Loads, but its mesh file does not exist: found when building the cloth.
weft: 1
cloth:
  mesh: meshes/no_such_flag.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
