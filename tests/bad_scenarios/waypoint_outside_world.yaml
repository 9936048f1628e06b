# expect: 4: people[0].waypoints[1]: waypoint is outside the world
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [2, 2], waypoints: [[3, 3], [12, 0]]}
