# expect: 4: robots: unknown key (did you mean 'robot'?)
world: {min: [-5, -5], max: [5, 5]}
robot: {pose: [0, 0, 0]}
robots: 2
