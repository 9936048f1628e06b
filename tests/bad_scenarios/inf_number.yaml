# expect: 4: people[0].start[0]: expected a finite number, got '-.inf'
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [-.inf, 0]}
