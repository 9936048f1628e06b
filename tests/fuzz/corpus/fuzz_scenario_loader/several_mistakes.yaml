# expect: 9: lidar.rays: value 0 is out of range [1, 100000]
# expect: 10: lidar.rnage_max: unknown key (did you mean 'range_max'?)
# expect: 11: duration: expected a number, got 'long'
# expect: 14: obstacles[0].circle.radius: radius must be > 0, got -1
# expect: 15: obstacles[1].wall: wall has zero length (from == to)
# expect: 17: people[0].goals: expected 'random' (or give waypoints:), got 'home'
# expect: 18: people[1].radius: duplicate key (first given on line 18)
world: {min: [-5, -5], max: [5, 5]}
lidar: {rays: 0,
        rnage_max: 3}
duration: long
dt: 0.05
obstacles:
  - circle: {center: [1, 1], radius: -1}
  - wall: {from: [2, 2], to: [2, 2]}
people:
  - {start: [3, 3], goals: home}
  - {start: [-3, 3], radius: 0.2, radius: 0.3}
