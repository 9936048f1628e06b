# expect: 6: lidar.rnage_max: unknown key (did you mean 'range_max'?)
world: {min: [-5, -5], max: [5, 5]}
lidar:
  rays: 360
  fov_deg: 360
  rnage_max: 3.0
