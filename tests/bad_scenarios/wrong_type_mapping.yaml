# expect: 3: lidar: expected a mapping, got a list
world: {min: [-5, -5], max: [5, 5]}
lidar: [360, 3.0]
