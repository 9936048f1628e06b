# expect: 4: robot.goal: the robot at the goal would leave the world (the goal must be at least the robot's radius, 0.25 m, inside the bounds)
world: {min: [-5, -5], max: [5, 5]}
robot:
  goal: [7, 0]
