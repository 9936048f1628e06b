# expect: 4: robot.goal: the goal is within goal_tolerance (0.3 m) of the robot's start: the episode would end before it began
world: {min: [-5, -5], max: [5, 5]}
robot:
  goal: [0.2, 0]
