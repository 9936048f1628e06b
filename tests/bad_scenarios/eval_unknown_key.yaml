# expect: 5: eval.range: unknown key (did you mean 'range_m'?)
world: {min: [-5, -5], max: [5, 5]}
eval:
  band_width_m: 0.5
  range: 2.5
