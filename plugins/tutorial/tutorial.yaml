# The tutorial plugin's scene (docs/writing-plugins.md): a square cloth dropped onto a wide
# box, where a vortex about the vertical axis through the box turns it against the friction
# of the box top and the drag of the air; at 3 s the vortex is reversed. With the plugin
# built out of tree:
#     weft run tutorial.yaml --plugin-dir build/plugins
#     weft-editor tutorial.yaml --plugin-dir build/plugins
weft: 1
name: Vortex over a box
cloth:
  grid: {rows: 16, cols: 16, width: 0.8, height: 0.8, origin: [-0.4, 0.45, -0.4], plane: xz}
  mass: 0.2
  springs:
    structural: {stiffness: 100000, damping: 0.05}
    shear: {stiffness: 500, damping: 0.05}
    bend: {stiffness: 50, damping: 0.01}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 1.0}
forces:
  - {type: springs}
  - {type: gravity}
  - {type: air_drag, coefficient: 0.001}
  - {type: vortex, center: [0, 0, 0], axis: [0, 1, 0], strength: 0.004, radius: 0.4,
     profile: rankine}
colliders:
  - {type: box, center: [0, 0, 0], half_extents: [1, 0.25, 1], response: contact, mu: 0.2,
     thickness: 0.01}
  - {type: plane, point: [0, -0.25, 0], normal: [0, 1, 0], response: contact, mu: 0.6}
events:
  - {at: 3.0, do: vortex.reverse}
