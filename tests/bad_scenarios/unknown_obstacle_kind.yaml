# expect: 4: obstacles[0].triangle: unknown obstacle kind
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - triangle: {center: [1, 1], size: 0.5}
