# Navigation (issue 12): the robot crosses a wall through a 1.4 m doorway. People on the far side walk
# to random goals and through the door; a person standing beside the door on the far side hides part of
# the room. Whoever is about to step through is hidden by the wall until the last metre.
name: nav_doorway
seed: 0
dt: 0.05
duration: 40
world:
  min: [-5, -5]
  max: [5, 5]
  walls: true
obstacles:
  - wall: {from: [0, 0.7], to: [0, 5], thickness: 0.2}
  - wall: {from: [0, -5], to: [0, -0.7], thickness: 0.2}
  - box: {center: [2.5, 2.5], size: [0.8, 0.8], angle_deg: 20}
  - circle: {center: [-2.5, -2.5], radius: 0.4}
people:
  # Two people shuttling through the door, out of phase with each other.
  - {start: [3.5, 1.5], speed: 1.0, waypoints: [[0.8, 0.0], [-3.5, -1.0], [-0.8, 0.0], [3.5, 1.5]]}
  - {start: [-3.0, 2.0], speed: 1.2, waypoints: [[-0.8, 0.0], [3.5, -1.5], [0.8, 0.0], [-3.0, 2.0]]}
  - {start: [0.8, 1.3], speed: 0.0}  # stands beside the door on the far side
  - random: {count: 6, radius: 0.2, speed: [0.8, 1.3], keepout: 1.5}
robot:
  start: [-4.0, 0.0, 0]
  goal: [4.0, 0.0]
  radius: 0.25
  v_max: 1.0
  accel_max: 1.0
  omega_max_deg: 90
  alpha_max_deg: 240
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
