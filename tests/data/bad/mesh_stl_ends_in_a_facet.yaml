# An ASCII STL cut short inside its first facet (a file truncated while it was copied):
# assimp's STL reader gave up on such files and kept what it had built of them; Weft's reads
# it to the end and says where it stopped.
# expect: stl_ends_in_a_facet.stl' (ASCII STL): line 5: expected `vertex` for corner 3 in facet 1 in solid 1 (a facet has three), found the end of the file
# line: 8
weft: 1
cloth:
  mesh: meshes/stl_ends_in_a_facet.stl
integrator: {type: semi_implicit_euler, dt: 0.001}
