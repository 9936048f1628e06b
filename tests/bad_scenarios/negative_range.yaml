# expect: 5: lidar.range_max: value -3 is out of range (0, 1000]
world: {min: [-5, -5], max: [5, 5]}
lidar:
  rays: 360
  range_max: -3
