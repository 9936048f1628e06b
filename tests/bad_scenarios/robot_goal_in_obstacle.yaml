# expect: 6: robot.goal: the goal is inside (or touching) obstacles[0]
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - circle: {center: [3, 0], radius: 0.5}
robot:
  goal: [3, 0.2]
