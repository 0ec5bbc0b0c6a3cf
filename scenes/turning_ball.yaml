# A cloth dropped on a ball that turns at 180 degrees per second about the vertical, with
# friction 0.4: the cloth lands, is carried round by the friction and twists into folds that
# wrap about the ball (after the rotating-sphere scene of the C-IPC paper, scaled down to
# run here in real time). Stiff cloth on xpbd at 60 Hz.
weft: 1
name: Cloth on a turning ball
description: A cloth carried round and twisted by a turning ball through friction
cloth:
  grid: {rows: 40, cols: 40, width: 1.6, height: 1.6, origin: [-0.8, 0.6, -0.8], plane: xz}
  mass: 0.5
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 500, damping: 0.05}
    bend: {stiffness: 20, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.5}
forces:
  - {type: springs}
  - {type: gravity}
colliders:
  - {type: sphere, name: ball, center: [0, 0, 0], radius: 0.5, mu: 0.4, pivot: [0, 0, 0],
     angular_velocity: [0, 3.14159265358979, 0]}
  - {type: self_collision}
