# A GLB file (a fuzzer's finding) of 63 bytes whose JSON chunk declares about 2 GB: assimp
# allocated and cleared that much before reading it. The header's total length (576 bytes) is
# not the file's, and the chunk does not fit in it: refused before assimp reads it.
# expect: json_chunk_of_2gb.glb': the header says the file has 576 bytes; it has 63
# line: 8
weft: 1
cloth:
  mesh: meshes/json_chunk_of_2gb.glb
integrator: {type: semi_implicit_euler, dt: 0.001}
