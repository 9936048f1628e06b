# expect: 4: people[0].start: person starts on top of the robot (robot.start)
world: {min: [-5, -5], max: [5, 5]}
people:
  - {start: [-3.8, 0], speed: 1.0}
robot: {start: [-4, 0, 0], goal: [4, 0]}
