# expect: 3: seed: expected a non-negative integer, got '-1'
world: {min: [-5, -5], max: [5, 5]}
seed: -1
