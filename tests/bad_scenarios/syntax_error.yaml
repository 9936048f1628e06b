# expect: 5: YAML syntax error
# An unclosed flow mapping: the parser gives up at the next line.
world: {min: [-5, -5], max: [5, 5]}
lidar: {rays: 360, range_max: 3
robot: {pose: [0, 0]}
