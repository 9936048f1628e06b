# expect: 4: people[0].random.count: value 5000000 is out of range [0, 100000]
world: {min: [-5, -5], max: [5, 5]}
people:
  - random: {count: 5000000}
