# expect: 2: (top level): expected a mapping, got a list
- world: {min: [-5, -5], max: [5, 5]}
- lidar: {rays: 360}
