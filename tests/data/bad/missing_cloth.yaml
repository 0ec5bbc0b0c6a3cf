# No cloth.
# expect: missing `cloth`
# line: 4
weft: 1
integrator: {type: semi_implicit_euler, dt: 0.001}
