# expect: 2: world: world.max must be greater than world.min in x and y
world: {min: [5, -5], max: [-5, 5]}
