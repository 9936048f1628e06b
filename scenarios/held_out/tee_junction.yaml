# Held out: never used to tune anything (scenarios/README.md, "Held-out scenes"). A T junction: the
# robot stands in the stem facing the bar, walkers cross the bar both ways behind the stem's two
# corners, and a bin stands beyond each corner where the LiDAR cannot see it (the occ_corner idea in
# another geometry).
name: tee_junction
seed: 0
dt: 0.05
duration: 30
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  - wall: {from: [-5.0, 1.2], to: [-1.0, 1.2]}
  - wall: {from: [1.0, 1.2], to: [5.0, 1.2]}
  - wall: {from: [-1.0, 1.2], to: [-1.0, -5.0]}
  - wall: {from: [1.0, 1.2], to: [1.0, -5.0]}
  - box: {center: [-1.9, 1.7], size: [0.4, 0.4]}
  - circle: {center: [1.9, 1.7], radius: 0.2}
people:
  - {start: [-4.0, 2.2], speed: 1.1, jitter_m: 0.15, start_phase: random, waypoints: [[4.0, 2.2], [4.0, 3.8], [-4.0, 3.8], [-4.0, 2.2]]}
  - {start: [-4.0, 2.2], speed: 1.0, jitter_m: 0.15, start_phase: random, waypoints: [[4.0, 2.2], [4.0, 3.8], [-4.0, 3.8], [-4.0, 2.2]]}
  - {start: [4.0, 1.8], speed: 1.2, jitter_m: 0.15, start_phase: random, waypoints: [[-4.0, 1.8], [-4.0, 4.2], [4.0, 4.2], [4.0, 1.8]]}
  - {start: [4.0, 1.8], speed: 0.9, jitter_m: 0.15, start_phase: random, waypoints: [[-4.0, 1.8], [-4.0, 4.2], [4.0, 4.2], [4.0, 1.8]]}
robot: {pose: [0, 0, 90], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
