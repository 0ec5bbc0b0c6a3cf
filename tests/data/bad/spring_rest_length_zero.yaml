# An authored spring of rest length 0.
# expect: cloth.springs.list[0].rest_length is 0; expected a number > 0
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
  springs:
    list:
      - [0, 1, 100, 0]
integrator: {type: semi_implicit_euler, dt: 0.001}
