# docs/sweeps.md's worked example: how stiff and how damped a curtain must be to hang still
# and stretch little. 3 stiffness scales (log-spaced) x 3 damping scales = 9 runs of the
# report's curtain, 2 simulated seconds each, keeping each run's statistics and last frame.
weft_sweep: 1
scene: ../curtain.yaml
duration: 2
vary:
  springs.stiffness_scale: {from: 0.01, to: 1, count: 3, log: true}
  springs.damping_scale: [0.1, 1, 10]
keep: [stats, last_frame]
