# A doorway: a wall across the room at y = 0.5 with a 1.6 m door in the middle; the robot stands
# 2 m in front of it. Beyond the wall, left and right of what the robot sees through the door,
# stand objects it never sees. Walkers really pass through the door (waypoints just before and
# after it, keeping right: northbound at x = -0.35, southbound at x = +0.35) and then turn towards
# a corner of the far room, past those objects, while still inside the robot's view cone through
# the door. Walkers coming back are hidden until they enter the cone. Stresses: never-seen static
# obstacles behind a wall, a narrow view cone, people appearing in a doorway.
name: occ_doorway
seed: 0
dt: 0.05
duration: 30
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  - wall: {from: [-5.0, 0.5], to: [-0.8, 0.5]}
  - wall: {from: [0.8, 0.5], to: [5.0, 0.5]}
  # Beyond the wall, outside the view cone through the door (hidden).
  - box: {center: [-1.45, 1.4], size: [0.4, 0.4]}
  - box: {center: [1.45, 1.4], size: [0.4, 0.4], angle_deg: 15}
people:
  # North through the door to a far corner, back south through it, to a near corner; the two far
  # corners in turn. All walkers on the same route at random phases.
  - {start: [-3.5, -2.5], speed: 1.1, jitter_m: 0.05, start_phase: random,
     waypoints: [[-0.35, -0.6], [-0.35, 1.1], [-2.8, 2.4], [0.35, 1.1], [0.35, -0.6], [3.5, -2.5],
                 [-0.35, -0.6], [-0.35, 1.1], [2.8, 2.4], [0.35, 1.1], [0.35, -0.6], [-3.5, -2.5]]}
  - {start: [-3.5, -2.5], speed: 1.0, jitter_m: 0.05, start_phase: random,
     waypoints: [[-0.35, -0.6], [-0.35, 1.1], [-2.8, 2.4], [0.35, 1.1], [0.35, -0.6], [3.5, -2.5],
                 [-0.35, -0.6], [-0.35, 1.1], [2.8, 2.4], [0.35, 1.1], [0.35, -0.6], [-3.5, -2.5]]}
  - {start: [-3.5, -2.5], speed: 1.2, jitter_m: 0.05, start_phase: random,
     waypoints: [[-0.35, -0.6], [-0.35, 1.1], [-2.8, 2.4], [0.35, 1.1], [0.35, -0.6], [3.5, -2.5],
                 [-0.35, -0.6], [-0.35, 1.1], [2.8, 2.4], [0.35, 1.1], [0.35, -0.6], [-3.5, -2.5]]}
robot: {pose: [0, -1.5, 90], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
