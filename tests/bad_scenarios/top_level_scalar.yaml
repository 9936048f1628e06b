# expect: 2: (top level): expected a mapping, got a scalar
just some text
