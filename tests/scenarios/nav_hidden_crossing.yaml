# The end-to-end oracle test's scenario (tests/nav_closed_loop_test.cpp): the robot drives east along
# y = 0; a person walks south along x = 1.45 behind a box (x 0.2..1.3, y 0.28..3.05) that hides them
# until they are within 1 m, timed so that a robot driving straight on meets them. No random parts:
# every seed is the same episode.
name: nav_hidden_crossing
dt: 0.05
duration: 20
world:
  min: [-5, -5]
  max: [5, 5]
  walls: true
obstacles:
  - box: {center: [0.75, 1.665], size: [1.1, 2.77]}
people:
  - {start: [1.45, 4.2], speed: 0.8, waypoints: [[1.45, -4.5]], loop: false}
robot:
  start: [-4.0, 0.0, 0]
  goal: [4.0, 0.0]
  v_max: 1.0
  accel_max: 1.0
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
