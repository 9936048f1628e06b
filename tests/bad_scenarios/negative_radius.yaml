# expect: 4: obstacles[0].circle.radius: radius must be > 0, got -0.3
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - circle: {center: [2, 2], radius: -0.3}
