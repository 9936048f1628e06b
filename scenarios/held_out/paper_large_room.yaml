# Held out: never used to tune anything (scenarios/README.md, "Held-out scenes"). paper.yaml in a
# 12 x 12 m room instead of 10 x 10 m (the same obstacles and walkers, spread thinner).
name: paper_large_room
seed: 0
dt: 0.05          # s, physics step
duration: 60      # s per seed
world:
  min: [-6, -6]
  max: [6, 6]
  walls: true
obstacles:
  - random: {count: [5, 9], size: [0.4, 1.0], box_fraction: 0.5, keepout: 0.9, margin: 0.5}
people:
  - random: {count: 10, radius: 0.2, speed: [0.8, 1.3], keepout: 0.8}
robot:
  pose: [0, 0, 0]  # x, y (m), yaw (deg)
  radius: 0.25
lidar:
  rays: 360
  fov_deg: 360
  range_max: 3.0
  rate_hz: 10
tracker:
  min_hits: 2
