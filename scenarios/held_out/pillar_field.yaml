# Held out: never used to tune anything (scenarios/README.md, "Held-out scenes"). A 12 x 12 m hall
# with a field of 10-14 thin pillars (0.3-0.5 m, mostly round) and 12 walkers.
name: pillar_field
seed: 0
dt: 0.05
duration: 45
world: {min: [-6, -6], max: [6, 6], walls: true}
obstacles:
  - random: {count: [10, 14], size: [0.3, 0.5], box_fraction: 0.2, keepout: 0.9, margin: 0.5}
people:
  - random: {count: 12, radius: 0.2, speed: [0.8, 1.3], keepout: 0.8}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
