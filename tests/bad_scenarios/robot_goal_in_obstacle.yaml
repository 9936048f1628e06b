# expect: 6: robot.goal: the robot at the goal would touch obstacles[0] (the goal must be at least the robot's radius, 0.25 m, from every obstacle)
world: {min: [-5, -5], max: [5, 5]}
obstacles:
  - circle: {center: [3, 0], radius: 0.5}
robot:
  goal: [3, 0.2]
