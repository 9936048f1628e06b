# An L-shaped corridor with a blind corner next to the robot: people coming round the corner are
# hidden by the wall until the last moment; the people walking ahead of the robot swerve first.
name: corridor
seed: 0
dt: 0.05
duration: 60
world:
  min: [-6, -6]
  max: [6, 6]
  walls: true
obstacles:
  # The inner block of the L: everything with x > -1.5 and y < 1.5 is solid except the robot's bay.
  - box: {center: [2.25, -3.75], size: [7.5, 4.5]}
  - wall: {from: [-1.5, 1.5], to: [6, 1.5], thickness: 0.2}
  - wall: {from: [-1.5, -6], to: [-1.5, -0.6], thickness: 0.2}
  # Clutter in the corridor, out of the robot's line of sight.
  - circle: {center: [-3.5, 3.5], radius: 0.35}
  - box: {center: [2.5, 3.6], size: [0.6, 0.6], angle_deg: 30}
  - circle: {center: [-4.2, -3.0], radius: 0.3}
people:
  # People loop through the corner; the robot stands in the corner's bay.
  - {start: [-4.5, -5.0], speed: 1.2, waypoints: [[-4.5, 4.5], [5.0, 4.0], [-4.5, 4.5], [-4.5, -5.0]]}
  - {start: [5.0, 3.0], speed: 1.0, waypoints: [[-3.0, 3.0], [-3.0, -5.0], [-3.0, 3.0], [5.0, 3.0]]}
  - {start: [-3.8, 0.0], speed: 0.0}  # a stationary person in the corridor
  - random: {count: 6, radius: 0.2, speed: [0.8, 1.3], keepout: 0.8}
robot:
  pose: [-0.8, 0.8, 0]
  radius: 0.25
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
