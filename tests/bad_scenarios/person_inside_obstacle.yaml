# expect: 6: people[0].start: person starts inside obstacles[0]
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - circle: {center: [3, 3], radius: 0.5}
people:
  - {start: [3.1, 3]}
