# expect: 6: eval.band_width_m: value 0 is out of range (0, 1000]
# expect: 7: eval.cell_m: value 0.001 is out of range [0.01, 10]
# expect: 8: eval.range_m: value -3 is out of range (0, 1000]
world: {min: [-5, -5], max: [5, 5]}
eval:
  band_width_m: 0
  cell_m: 0.001
  range_m: -3
