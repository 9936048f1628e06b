# expect: 3: dt: expected a finite number, got '.nan'
world: {min: [-5, -5], max: [5, 5]}
dt: .nan
