# expect: 2: world: required key is missing
lidar: {rays: 360}
robot: {pose: [0, 0]}
