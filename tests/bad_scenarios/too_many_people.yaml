# expect: 4: people: more people than fit
world: {min: [-2, -2], max: [2, 2]}
people:
  - random: {count: 40, radius: 0.2, speed: [0.8, 1.2]}
