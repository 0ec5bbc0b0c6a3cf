# An authored spring from a vertex to itself.
# expect: cloth.springs.list[0] joins vertex 3 to itself
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    list:
      - [3, 3, 100, 0.5]
integrator: {type: semi_implicit_euler, dt: 0.001}
