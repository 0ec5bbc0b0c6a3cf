# The two quads of tests/data/uv_seam_shared.obj, whose shared edge is a texture seam.
weft: 1
name: Texture seam
cloth:
  mesh: ../uv_seam_shared.obj
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: springs}
