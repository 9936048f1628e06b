# expect: 4: obstacles[0]: polygon must be convex
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - polygon: [[1, 1], [3, 1], [2, 1.5], [3, 3], [1, 3]]
