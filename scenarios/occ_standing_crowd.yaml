# A standing crowd: pairs of people stand chatting about 1.1 m from the robot on six bearings. Each
# pair hides a low obstacle (a bag, a bench end) 2.4 m out; walkers weave through the room on loops
# that pass those obstacles between the groups. The standing people move a little per seed, so the
# shadows (and which obstacles they hide) change. Stresses: people hiding obstacles, people hiding
# people, never-seen static obstacles.
name: occ_standing_crowd
seed: 0
dt: 0.05
duration: 30
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  - circle: {center: [0.0, 2.4], radius: 0.2}
  - circle: {center: [0.0, -2.4], radius: 0.2}
  - box: {center: [2.08, 1.2], size: [0.35, 0.35], angle_deg: 30}
  - box: {center: [-2.08, 1.2], size: [0.35, 0.35], angle_deg: -30}
  - circle: {center: [2.08, -1.2], radius: 0.2}
  - circle: {center: [-2.08, -1.2], radius: 0.2}
people:
  # Standing pairs (stationary occluders), 0.42 m apart, across each bearing.
  - {start: [-0.21, 1.1], speed: 0, jitter_m: 0.03}
  - {start: [0.21, 1.1], speed: 0, jitter_m: 0.03}
  - {start: [-0.21, -1.1], speed: 0, jitter_m: 0.03}
  - {start: [0.21, -1.1], speed: 0, jitter_m: 0.03}
  - {start: [0.85, 0.77], speed: 0, jitter_m: 0.03}
  - {start: [1.06, 0.41], speed: 0, jitter_m: 0.03}
  - {start: [-0.85, 0.77], speed: 0, jitter_m: 0.03}
  - {start: [-1.06, 0.41], speed: 0, jitter_m: 0.03}
  - {start: [0.85, -0.77], speed: 0, jitter_m: 0.03}
  - {start: [1.06, -0.41], speed: 0, jitter_m: 0.03}
  - {start: [-0.85, -0.77], speed: 0, jitter_m: 0.03}
  - {start: [-1.06, -0.41], speed: 0, jitter_m: 0.03}
  # Walkers on a hexagonal loop 2.4 m out, through the hidden obstacles, all clockwise (one-way:
  # no head-on deadlocks), at random phases.
  - {start: [0.0, 3.2], speed: 1.0, jitter_m: 0.1, start_phase: random, waypoints: [[2.77, 1.6], [2.77, -1.6], [0.0, -3.2], [-2.77, -1.6], [-2.77, 1.6], [0.0, 3.2]]}
  - {start: [0.0, 3.2], speed: 1.1, jitter_m: 0.1, start_phase: random, waypoints: [[2.77, 1.6], [2.77, -1.6], [0.0, -3.2], [-2.77, -1.6], [-2.77, 1.6], [0.0, 3.2]]}
  - {start: [0.0, 3.2], speed: 0.9, jitter_m: 0.1, start_phase: random, waypoints: [[2.77, 1.6], [2.77, -1.6], [0.0, -3.2], [-2.77, -1.6], [-2.77, 1.6], [0.0, 3.2]]}
  - {start: [0.0, 3.2], speed: 1.2, jitter_m: 0.1, start_phase: random, waypoints: [[2.77, 1.6], [2.77, -1.6], [0.0, -3.2], [-2.77, -1.6], [-2.77, 1.6], [0.0, 3.2]]}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
