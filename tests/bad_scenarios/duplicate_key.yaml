# expect: 5: lidar.rays: duplicate key (first given on line 4)
world: {min: [-5, -5], max: [5, 5]}
lidar:
  rays: 360
  rays: 0
