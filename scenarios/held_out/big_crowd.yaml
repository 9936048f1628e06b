# Held out: never used to tune anything (scenarios/README.md, "Held-out scenes"). A 12 x 12 m hall
# with 30 walkers, 4 people standing and 2-4 boxes or columns: more walkers than crowd.yaml (22),
# fewer standing (8 there), a bigger room.
name: big_crowd
seed: 0
dt: 0.05
duration: 40
world: {min: [-6, -6], max: [6, 6], walls: true}
obstacles:
  - random: {count: [2, 4], size: [0.4, 0.8], box_fraction: 0.5, keepout: 1.2, margin: 0.5}
people:
  - random: {count: 30, stationary: 4, radius: 0.2, speed: [0.7, 1.3], keepout: 0.7}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
