# Navigation (issue 12): the robot drives east along a corridor and turns north round a blind corner.
# The block hides the northern corridor until the robot is at the corner; people walk down it and
# out into the robot's corridor, so they appear close and in front.
name: nav_blind_corner
seed: 0
dt: 0.05
duration: 40
world:
  min: [-6, -6]
  max: [6, 6]
  walls: true
obstacles:
  - box: {center: [-3.0, 2.25], size: [6.0, 7.5]}    # the block: x < 0, y > -1.5 is solid
  - box: {center: [3.75, -4.0], size: [4.5, 4.0]}    # south-east block: the corridor is y in [-2, -1.5+...]
  - circle: {center: [4.5, 1.0], radius: 0.35}
people:
  # People who come down the northern corridor and turn west into the robot's corridor.
  - {start: [0.8, 5.0], speed: 1.1, waypoints: [[0.8, -0.5], [-5.0, -2.5], [0.8, -0.5], [0.8, 5.0]]}
  - {start: [1.8, 3.0], speed: 1.0, waypoints: [[1.8, -1.0], [-4.5, -3.5], [1.8, -1.0], [1.8, 5.5]]}
  - {start: [0.4, 1.2], speed: 0.0}  # standing at the corner's mouth: hides the corridor behind it
  - random: {count: 6, radius: 0.2, speed: [0.8, 1.3], keepout: 1.5}
robot:
  start: [-5.0, -3.0, 0]
  goal: [1.3, 5.0]
  radius: 0.25
  v_max: 1.0
  accel_max: 1.0
  omega_max_deg: 90
  alpha_max_deg: 240
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
