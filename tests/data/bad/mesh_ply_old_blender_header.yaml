# A PLY file as an old Blender (2.47) wrote it, with a header line that is neither a comment
# nor a keyword: assimp skips it, and so does the check before it.
# outcome: loads
# result: 4 particles, 6 springs, 2 triangles
weft: 1
cloth:
  mesh: meshes/old_blender_header.ply
integrator: {type: semi_implicit_euler, dt: 0.001}
