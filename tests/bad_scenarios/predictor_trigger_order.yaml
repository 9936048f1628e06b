# expect: 5: predictor.trigger_max_turn_rad: must be >= trigger_mean_turn_rad (0.05)
# expect: 6: predictor.gate_radius: unknown key (did you mean 'gate_radius_m'?)
world: {min: [-5, -5], max: [5, 5]}
predictor:
  trigger_max_turn_rad: 0.01
  gate_radius: 0.7
