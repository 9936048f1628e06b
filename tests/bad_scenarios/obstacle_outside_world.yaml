# expect: 5: obstacles[1]: obstacle is outside the world bounds
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - circle: {center: [2, 2], radius: 0.3}
  - box: {center: [7.5, 0], size: [1, 1]}
