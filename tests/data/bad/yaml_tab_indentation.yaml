# A tab in the indentation (YAML indents with spaces only).
# expect: a tab in the indentation; YAML indents with spaces only
# line: 6
weft: 1
cloth:
	grid: {rows: 4, cols: 4}
integrator: {type: semi_implicit_euler, dt: 0.001}
