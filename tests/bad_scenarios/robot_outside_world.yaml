# expect: 3: robot.pose: robot is outside the world bounds
world: {min: [-5, -5], max: [5, 5]}
robot: {pose: [6, 0, 0]}
