# expect: 4: obstacles[0].polygon[1][1]: expected a finite number, got '.NaN'
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - polygon: [[1, 1], [2, .NaN], [1, 2]]
