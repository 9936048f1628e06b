# expect: 4: tabs are not allowed in YAML (use spaces)
world: {min: [-5, -5], max: [5, 5]}
lidar:
	rays: 360
