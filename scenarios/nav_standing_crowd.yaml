# Navigation (issue 12): the robot crosses a room through a loose standing crowd (people hide people);
# walkers cross the room behind the standing people, hidden until they step out between them.
name: nav_standing_crowd
seed: 0
dt: 0.05
duration: 40
world:
  min: [-5, -5]
  max: [5, 5]
  walls: true
people:
  # The standing crowd: two loose rows across the robot's straight line, gaps of ~1 m.
  - {start: [-1.0, 0.9], speed: 0.0}
  - {start: [-1.0, -0.9], speed: 0.0}
  - {start: [-0.9, 2.4], speed: 0.0}
  - {start: [-1.1, -2.5], speed: 0.0}
  - {start: [0.9, 0.2], speed: 0.0}
  - {start: [1.0, 1.7], speed: 0.0}
  - {start: [1.1, -1.5], speed: 0.0}
  - {start: [0.0, 3.3], speed: 0.0}
  - {start: [0.1, -3.4], speed: 0.0}
  # Walkers crossing between the rows, north-south, out of phase.
  - {start: [0.0, 4.2], speed: 1.1, waypoints: [[0.0, -4.2], [0.0, 4.2]]}
  - {start: [0.2, -4.2], speed: 1.0, waypoints: [[0.2, 4.2], [0.2, -4.2]]}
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
