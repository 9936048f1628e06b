# expect: 5: people[1].start: person starts overlapping people[0] (centres 0.05 m apart, radii sum 0.4 m)
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [2, 2], radius: 0.2}
  - {start: [2.05, 2], radius: 0.2}
  - {start: [2.45, 2], radius: 0.2}
