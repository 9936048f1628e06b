# Held out: never used to tune anything (scenarios/README.md, "Held-out scenes"). A 14 x 14 m hall
# with 3-5 large obstacles and 6 fast walkers: few swerves, much open floor.
name: sparse_hall
seed: 0
dt: 0.05
duration: 60
world: {min: [-7, -7], max: [7, 7], walls: true}
obstacles:
  - random: {count: [3, 5], size: [0.5, 1.2], box_fraction: 0.6, keepout: 1.0, margin: 0.5}
people:
  - random: {count: 6, radius: 0.2, speed: [0.9, 1.4], keepout: 0.8}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
