# expect: 5: obstacles[0]: the robot is inside (or touching) this obstacle
world: {min: [-5, -5], max: [5, 5]}
robot: {pose: [1, 1, 0], radius: 0.25}
obstacles:
  - box: {center: [1.2, 1], size: [1, 1]}
