# expect: 4: obstacles.random: could not place generated obstacle
world: {min: [-3, -3], max: [3, 3], walls: true}
obstacles:
  - random: {count: 200}
