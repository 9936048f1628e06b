# Held out: never used to tune anything (scenarios/README.md, "Held-out scenes"). paper.yaml with
# person-sized obstacles: 5-9 poles, bins and bollards of 0.3-0.5 m (paper.yaml: 0.4-1.0 m), 20 % boxes.
name: paper_small_obstacles
seed: 0
dt: 0.05          # s, physics step
duration: 60      # s per seed
world:
  min: [-5, -5]
  max: [5, 5]
  walls: true
obstacles:
  - random: {count: [5, 9], size: [0.3, 0.5], box_fraction: 0.2, keepout: 0.9, margin: 0.5}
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
