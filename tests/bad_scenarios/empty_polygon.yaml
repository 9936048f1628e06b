# expect: 4: obstacles[0]: polygon needs 3 to 8 vertices, got 0
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - polygon: []
