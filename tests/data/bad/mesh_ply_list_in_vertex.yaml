# A PLY file (a fuzzer's finding) with a list in its vertex element whose count is missing at
# the end of a line: assimp asked for 32 GiB. Its third coordinate is named `2`, not `z`: Weft's
# PLY reader refuses the header before it reads a line.
# expect: list_in_vertex_32gib.ply': element 'vertex' has no property 'z' (a vertex needs x, y and z)
# line: 8
weft: 1
cloth:
  mesh: meshes/list_in_vertex_32gib.ply
integrator: {type: semi_implicit_euler, dt: 0.001}
