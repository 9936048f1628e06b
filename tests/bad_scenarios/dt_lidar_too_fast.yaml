# expect: 4: lidar.rate_hz: 1 / (rate_hz * dt) must be a whole number of physics steps, got 0.5; at dt 0.1 s the LiDAR fires at most every step (10 Hz): for 20 Hz set dt to 0.05 or a whole fraction of it
world: {min: [-5, -5], max: [5, 5]}
dt: 0.1
lidar: {rays: 360, rate_hz: 20}
