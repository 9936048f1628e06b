# A colonnade: two rows of pillars north and south of the robot. The inner pillars (1 m away) hide
# the outer pillars standing right behind them on the same bearing, so the LiDAR never sees those;
# walkers stroll along the outer rows and must swerve around the hidden pillars while they are in
# the gaps of the inner row, in plain view. Stresses: never-seen static obstacles, people in and
# out of pillar shadows. See scenarios/README.md.
name: occ_colonnade
seed: 0
dt: 0.05
duration: 30
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  # Inner row (seen): the occluders.
  - circle: {center: [0.0, 1.0], radius: 0.3}
  - circle: {center: [-1.0, 1.0], radius: 0.3}
  - circle: {center: [1.0, 1.0], radius: 0.3}
  - circle: {center: [0.0, -1.0], radius: 0.3}
  - circle: {center: [-1.0, -1.0], radius: 0.3}
  - circle: {center: [1.0, -1.0], radius: 0.3}
  # Outer row (hidden): on the bearings of the inner pillars, 2.3 m out.
  - circle: {center: [0.0, 2.3], radius: 0.25}
  - circle: {center: [-2.0, 2.0], radius: 0.25}
  - circle: {center: [2.0, 2.0], radius: 0.25}
  - circle: {center: [0.0, -2.3], radius: 0.25}
  - circle: {center: [-2.0, -2.0], radius: 0.25}
  - circle: {center: [2.0, -2.0], radius: 0.25}
people:
  # Walkers on two one-way loops: eastbound through each outer row (y = +-2.2), back out of range
  # (y = +-3.9); per seed their waypoints and phase vary. One-way loops: no head-on deadlocks.
  - {start: [-3.8, 2.2], speed: 1.1, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, 2.2], [3.8, 3.9], [-3.8, 3.9], [-3.8, 2.2]]}
  - {start: [-3.8, 2.2], speed: 1.0, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, 2.2], [3.8, 3.9], [-3.8, 3.9], [-3.8, 2.2]]}
  - {start: [-3.8, -2.2], speed: 1.2, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, -2.2], [3.8, -3.9], [-3.8, -3.9], [-3.8, -2.2]]}
  - {start: [-3.8, -2.2], speed: 0.9, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, -2.2], [3.8, -3.9], [-3.8, -3.9], [-3.8, -2.2]]}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
