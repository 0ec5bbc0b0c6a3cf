# The sweep fuzzer's seed beside the repository's own wseep: combinations, a random sample,
# every kind of value and what a run keeps. The fuzzer names its sweep in scenes/sweeps/, so
# ../default.yaml is the default scene.
weft_sweep: 0
scene: ../default.yaml
steps: 10
combinations:
  - {gravity.g - 0,[:9.81, 0], springs.enabled: true}
  - {gravity.g: [0, -1.62, 0], springs.enabled: false}
vary:
  springs.stiffness_scale: {from: 0.5, to: 2}
  cloth.grid.rows: [8, 16]
sample: {random: 4, seed: 7}
keep: [stats, last_frame, cFoth.pc2]
: 0.5, 2
