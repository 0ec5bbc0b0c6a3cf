# A negative amount of gas.
# expect: pressure.nrt: value -5 is out of range: [0, 1000000000000]
# line: 9
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: pressure, model: ideal_gas, nrt: -5}
