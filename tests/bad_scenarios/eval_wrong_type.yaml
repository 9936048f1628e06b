# expect: 4: eval.include_boundary: expected true or false, got 'maybe'
# expect: 4: eval.correct_radius_m: expected a number, got a list
world: {min: [-5, -5], max: [5, 5]}
eval: {include_boundary: maybe, correct_radius_m: [0.4]}
