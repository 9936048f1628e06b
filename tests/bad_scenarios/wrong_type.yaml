# expect: 4: duration: expected a number, got 'one minute'
world: {min: [-5, -5], max: [5, 5]}
dt: 0.05
duration: one minute
