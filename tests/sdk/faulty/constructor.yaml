# A force whose constructor throws (weft_faulty.so).
weft: 1
cloth:
  grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: gravity}
  - {type: faulty_constructor}
