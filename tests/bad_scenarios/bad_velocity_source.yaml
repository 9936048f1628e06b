# expect: 3: predictor.velocity_source: expected current, previous, window_mean or window_start, got 'future'
world: {min: [-5, -5], max: [5, 5]}
predictor: {window_s: 1.0, velocity_source: future}
