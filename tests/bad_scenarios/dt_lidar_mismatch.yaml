# expect: 4: lidar.rate_hz: 1 / (rate_hz * dt) must be a whole number of physics steps, got 2.66667; at dt 0.05 s rate_hz 6.66667 or 10 fits
world: {min: [-5, -5], max: [5, 5]}
dt: 0.05
lidar: {rays: 360, rate_hz: 7.5}
