# expect: 4: people[0].radius: value -0.2 is out of range (0, 10]
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [2, 2], radius: -0.2}
