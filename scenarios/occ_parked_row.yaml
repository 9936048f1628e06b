# A row of parked boxes (cars nose-in, crates) 1 m north and south of the robot. Behind each box, on
# the pavement, stands a small object (a bin, a bollard) the LiDAR never sees; pedestrians walking the
# pavement swerve around it in the gaps between the boxes, where the robot sees them. Random clutter
# elsewhere varies per seed. Stresses: never-seen static obstacles behind long occluders.
name: occ_parked_row
seed: 0
dt: 0.05
duration: 30
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  # Parked boxes (seen), nose towards the robot: 0.6 m wide, 1.2 m long, 1.3 m apart.
  - box: {center: [0.0, 1.6], size: [0.6, 1.2]}
  - box: {center: [-1.3, 1.6], size: [0.6, 1.2]}
  - box: {center: [1.3, 1.6], size: [0.6, 1.2]}
  - box: {center: [0.0, -1.6], size: [0.6, 1.2]}
  - box: {center: [-1.3, -1.6], size: [0.6, 1.2]}
  - box: {center: [1.3, -1.6], size: [0.6, 1.2]}
  # Hidden objects on the pavement behind the boxes, in their shadows.
  - box: {center: [0.0, 2.7], size: [0.35, 0.35]}
  - circle: {center: [-1.7, 2.45], radius: 0.18}
  - circle: {center: [1.7, 2.45], radius: 0.18}
  - box: {center: [0.0, -2.7], size: [0.35, 0.35], angle_deg: 20}
  - circle: {center: [-1.7, -2.45], radius: 0.18}
  - circle: {center: [1.7, -2.45], radius: 0.18}
  - random: {count: [0, 3], size: [0.3, 0.6], keepout: 2.0, margin: 0.4}
people:
  # Pedestrians on the pavements (2.65 m out), eastbound, back out of range: one-way loops.
  - {start: [-3.8, 2.65], speed: 1.1, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, 2.65], [3.8, 3.9], [-3.8, 3.9], [-3.8, 2.65]]}
  - {start: [-3.8, 2.65], speed: 1.0, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, 2.65], [3.8, 3.9], [-3.8, 3.9], [-3.8, 2.65]]}
  - {start: [-3.8, -2.65], speed: 1.2, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, -2.65], [3.8, -3.9], [-3.8, -3.9], [-3.8, -2.65]]}
  - {start: [-3.8, -2.65], speed: 0.9, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, -2.65], [3.8, -3.9], [-3.8, -3.9], [-3.8, -2.65]]}
  # Someone walking between the rows, past the robot.
  - {start: [-3.8, 0.5], speed: 1.0, jitter_m: 0.1, start_phase: random, waypoints: [[3.8, 0.5], [3.8, -0.5], [-3.8, -0.5], [-3.8, 0.5]]}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
