# expect: 4: YAML syntax error
world: {min: [-5, -5], max: [5, 5]}
lidar:
	rays: 360
