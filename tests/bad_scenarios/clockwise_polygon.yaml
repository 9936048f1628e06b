# expect: 4: obstacles[0]: polygon vertices must be counter-clockwise
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - polygon: [[1, 1], [1, 2], [2, 2], [2, 1]]
