# expect: 4: robot.goal: the goal is outside the world bounds
world: {min: [-5, -5], max: [5, 5]}
robot:
  goal: [7, 0]
