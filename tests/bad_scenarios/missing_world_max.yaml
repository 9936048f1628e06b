# expect: 2: world.max: required key is missing
world: {min: [-5, -5]}
