# A list where the scene map belongs.
# expect: the scene: expected a map, got a list
# line: 4
- weft: 1
- cloth: {grid: {}}
