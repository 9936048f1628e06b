# A dense crowd with stationary people: groups standing around the robot hide most of the room,
# while walkers weave between them and the static clutter. People hide people here.
name: crowd
seed: 0
dt: 0.05
duration: 45
world:
  min: [-5, -5]
  max: [5, 5]
  walls: true
obstacles:
  - random: {count: [3, 6], size: [0.3, 0.7], box_fraction: 0.3, keepout: 1.2, margin: 0.5}
people:
  - random: {count: 22, stationary: 8, radius: 0.2, speed: [0.7, 1.2], keepout: 0.7}
robot:
  pose: [0, 0, 0]
  radius: 0.25
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10, noise_sigma: 0.01}
tracker: {min_hits: 2, position_noise: 0.02, velocity_noise: 0.05}
