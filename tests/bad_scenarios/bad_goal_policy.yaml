# expect: 4: people[0].goals: expected 'random' (or give waypoints:), got 'nearest'
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [2, 2], goals: nearest}
