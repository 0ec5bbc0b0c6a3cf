# Pressure on a closed tetrahedron one of whose faces is turned over (meshes/
# tetrahedron_misturned.obj): inside and outside disagree along its edges.
# expect: balloon: the cloth's triangles are not oriented consistently
# line: 11
weft: 1
cloth:
  mesh: meshes/tetrahedron_misturned.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity}
  - {type: pressure, name: balloon, model: ideal_gas}
