# expect: 5: lidar.rays: value 0 is out of range [1, 100000]
world: {min: [-5, -5], max: [5, 5]}
lidar:
  fov_deg: 360
  rays: 0
