# A PLY file (a fuzzer's finding) with a list in its vertex element whose count is missing at
# the end of a line: assimp would ask for 32 GiB.
# expect: list_in_vertex_32gib.ply': vertex 2: the line ends before the count of its list
# line: 7
weft: 1
cloth:
  mesh: meshes/list_in_vertex_32gib.ply
integrator: {type: semi_implicit_euler, dt: 0.001}
