# A top-level key the format does not have.
# expect: unknown key 'solver' in the scene
# expect: valid keys: weft, name, cloth, integrator, forces, colliders, constraints, events
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
solver: fast
