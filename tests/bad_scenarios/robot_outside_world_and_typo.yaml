# expect: 4: robot.pose: robot is outside the world bounds
# expect: 5: lidar.fov: unknown key (did you mean 'fov_deg'?)
world: {min: [-5, -5], max: [5, 5]}
robot: {pose: [6, 0, 0]}
lidar: {fov: 270}
