, AÙ˜–d of NaN ro .nan, cols: 4}
integrator: {ty0pe: semi_impl{icit_euler, dt:i_implicit_euler, dt: 0.001}
