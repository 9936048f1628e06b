# Navigation (issue 12), the occlusion scene: the robot drives east along a 2 m pavement between a row of
# market stalls (north, 2.5 x 1.8 m, 0.7 m passages between them, the robot's centre 0.6 m from their
# fronts) and a shop front (south, a 1.2 m door facing each passage). People cut through the passages
# from the square behind the stalls, straight across the pavement into the shops and back, at a brisk
# 1.3-1.5 m/s. A stall hides whoever is in the passage until they are about to step out in front of the
# robot; nobody else is on the pavement. What it tests: whether knowing the hidden space (the people in
# the passages) lets the robot slow down or keep clear before the LiDAR's first sighting. The oracle's
# layer (eval/README.md, Navigation) knows them; lidar_only does not. Every seed draws each walker's
# place on its loop (start_phase: random), so seeds differ in who steps out when the robot passes.
name: nav_occluded_crossing
seed: 0
dt: 0.05
duration: 30
world:
  min: [-7.5, -4]
  max: [7.5, 4.5]
  walls: true
obstacles:
  # The stalls: fronts at y = 0.6, passages centred on x = -4.65, -1.45, 1.75, 4.95.
  - box: {center: [-6.25, 1.5], size: [2.5, 1.8]}
  - box: {center: [-3.05, 1.5], size: [2.5, 1.8]}
  - box: {center: [0.15, 1.5], size: [2.5, 1.8]}
  - box: {center: [3.35, 1.5], size: [2.5, 1.8]}
  - box: {center: [6.4, 1.5], size: [2.2, 1.8]}
  # The shop front, doors facing the passages.
  - wall: {from: [-7.5, -1.4], to: [-5.25, -1.4], thickness: 0.2}
  - wall: {from: [-4.05, -1.4], to: [-2.05, -1.4], thickness: 0.2}
  - wall: {from: [-0.85, -1.4], to: [1.15, -1.4], thickness: 0.2}
  - wall: {from: [2.35, -1.4], to: [4.35, -1.4], thickness: 0.2}
  - wall: {from: [5.55, -1.4], to: [7.5, -1.4], thickness: 0.2}
people:
  # Two people per passage: square (y = 3.8) -> through the passage and the door -> shop (y = -3.3) -> back.
  - {start: [-4.65, 3.8], speed: 1.4, waypoints: [[-4.65, -3.3], [-4.65, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [-4.65, 3.8], speed: 1.5, waypoints: [[-4.65, -3.3], [-4.65, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [-1.45, 3.8], speed: 1.3, waypoints: [[-1.45, -3.3], [-1.45, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [-1.45, 3.8], speed: 1.4, waypoints: [[-1.45, -3.3], [-1.45, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [1.75, 3.8], speed: 1.5, waypoints: [[1.75, -3.3], [1.75, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [1.75, 3.8], speed: 1.3, waypoints: [[1.75, -3.3], [1.75, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [4.95, 3.8], speed: 1.4, waypoints: [[4.95, -3.3], [4.95, 3.8]], start_phase: random, jitter_m: 0.05}
  - {start: [4.95, 3.8], speed: 1.5, waypoints: [[4.95, -3.3], [4.95, 3.8]], start_phase: random, jitter_m: 0.05}
robot:
  start: [-7.0, 0.0, 0]
  goal: [7.0, 0.0]
  radius: 0.25
  v_max: 1.0
  accel_max: 1.0
  omega_max_deg: 90
  alpha_max_deg: 240
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
