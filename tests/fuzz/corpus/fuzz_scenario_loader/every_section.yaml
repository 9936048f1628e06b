name: every_section
seed: 3
dt: 0.05
duration: 10
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  - circle: {center: [2, 2], radius: 0.3}
  - box: {center: [-2, 2], size: [1, 0.5], angle_deg: 30}
  - polygon: [[2, -2], [3, -2], [3, -1]]
  - wall: {from: [-4, -4], to: [-4, -2], thickness: 0.2}
  - random: {count: [2, 4], size: [0.3, 0.6], box_fraction: 0.5, keepout: 1.5, margin: 0.3}
people:
  - {start: [1, -3], speed: 1.0, waypoints: [[1, 3], [-1, 3]], loop: true}
  - {start: [-1, -3], speed: 0.0}
  - {start: [3, 0], goals: random, radius: 0.2}
  - random: {count: 5, stationary: 2, radius: 0.2, speed: [0.8, 1.3], keepout: 0.8}
walker: {reaction_distance: 1.0, reaction_fov_deg: 120, repulsion_gain: 2.5, turn_rate_max_deg: 340,
         accel_max: 3, goal_tolerance: 0.3, goal_min_distance: 3}
robot: {pose: [0, 0, 90], radius: 0.25}
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10, noise_sigma: 0.01}
tracker: {min_hits: 2, position_noise: 0.02, velocity_noise: 0.05}
predictor: {window_s: 1.0, velocity_source: window_mean, sector_count: 36, enable_fusion: true,
            gate_radius_m: 1.0, retention_s: 3, cost_min: 0.1}
