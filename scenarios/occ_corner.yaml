# Blind corners: two building blocks, one north-west (corner at (1.5, 1)) and one south-east
# (corner at (-1.5, -1)), leave the robot in a 2 m passage between them. Just round each corner,
# against the block, stand objects the robot cannot see past the corner. Walkers circulate through
# the passage (eastbound north of the robot, westbound south of it) and turn round the corners,
# swerving around those objects while they are still in the robot's view; on the far side of the
# blocks they are hidden. Loops without U-turns, so no walker pins itself against a wall.
# Stresses: never-seen static obstacles behind a wall edge, people appearing round a corner.
name: occ_corner
seed: 0
dt: 0.05
duration: 30
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  # The blocks' walls (seen).
  - wall: {from: [-5.0, 1.0], to: [1.5, 1.0]}
  - wall: {from: [1.5, 1.0], to: [1.5, 5.0]}
  - wall: {from: [5.0, -1.0], to: [-1.5, -1.0]}
  - wall: {from: [-1.5, -1.0], to: [-1.5, -5.0]}
  # Round the corners (hidden): beyond the rays that graze the corners (1.5, 1) and (-1.5, -1).
  - box: {center: [1.8, 1.7], size: [0.4, 0.4]}
  - circle: {center: [1.75, 2.45], radius: 0.18}
  - box: {center: [-1.8, -1.7], size: [0.4, 0.4]}
  - circle: {center: [-1.75, -2.45], radius: 0.18}
people:
  # One loop: north round the NE corner, back west south of the robot, south round the SW corner.
  - {start: [-1.0, 0.6], speed: 1.1, jitter_m: 0.1, start_phase: random,
     waypoints: [[2.5, 0.6], [2.5, 3.5], [3.6, 2.5], [3.6, -0.2], [1.0, -0.6], [-2.5, -0.6], [-2.5, -3.5],
                 [-3.6, -2.5], [-3.6, 0.2], [-1.0, 0.6]]}
  - {start: [-1.0, 0.6], speed: 1.0, jitter_m: 0.1, start_phase: random,
     waypoints: [[2.5, 0.6], [2.5, 3.5], [3.6, 2.5], [3.6, -0.2], [1.0, -0.6], [-2.5, -0.6], [-2.5, -3.5],
                 [-3.6, -2.5], [-3.6, 0.2], [-1.0, 0.6]]}
  - {start: [-1.0, 0.6], speed: 1.2, jitter_m: 0.1, start_phase: random,
     waypoints: [[2.5, 0.6], [2.5, 3.5], [3.6, 2.5], [3.6, -0.2], [1.0, -0.6], [-2.5, -0.6], [-2.5, -3.5],
                 [-3.6, -2.5], [-3.6, 0.2], [-1.0, 0.6]]}
  - {start: [-1.0, 0.6], speed: 0.9, jitter_m: 0.1, start_phase: random,
     waypoints: [[2.5, 0.6], [2.5, 3.5], [3.6, 2.5], [3.6, -0.2], [1.0, -0.6], [-2.5, -0.6], [-2.5, -3.5],
                 [-3.6, -2.5], [-3.6, 0.2], [-1.0, 0.6]]}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
