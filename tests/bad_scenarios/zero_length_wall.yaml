# expect: 4: obstacles[0].wall: wall has zero length (from == to)
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - wall: {from: [1, 1], to: [1, 1]}
