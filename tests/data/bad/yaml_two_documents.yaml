# A second YAML document after the scene.
# expect: a scene file holds one YAML document
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
---
name: second
