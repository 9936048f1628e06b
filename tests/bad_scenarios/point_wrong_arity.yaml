# expect: 4: people[0].start: expected a point [x, y], got a list of 3 items
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [1, 2, 3]}
