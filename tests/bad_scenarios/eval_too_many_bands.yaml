# expect: 7: eval.band_width_m: range_m / band_width_m gives 400 distance bands; at most 200 are allowed
# expect: 8: eval.cell_m: a 8000 x 8000 grid per frame is too fine (at most 4000000 cells); use a larger cell_m or a smaller range_m
# range_m defaults to lidar.range_max (40 m here).
world: {min: [-50, -50], max: [50, 50]}
lidar: {range_max: 40}
eval:
  band_width_m: 0.1
  cell_m: 0.01
