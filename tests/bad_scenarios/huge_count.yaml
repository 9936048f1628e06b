# expect: 4: obstacles[0].random.count: count must be <= 10000
world: {min: [-50, -50], max: [50, 50]}
obstacles:
  - random: {count: [1, 900000000], size: 0.3}
