# expect: 4: obstacles[0].random.count: range [min, max] has max < min
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - random: {count: [9, 5]}
