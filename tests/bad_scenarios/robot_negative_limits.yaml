# expect: 7: robot.v_max: value -1 is out of range (0, 100]
# expect: 8: robot.accel_max: value 0 is out of range (0, 1000]
# expect: 9: robot.omega_max_deg: value -90 is out of range (0, 100000]
world: {min: [-5, -5], max: [5, 5]}
robot:
  goal: [4, 0]
  v_max: -1
  accel_max: 0
  omega_max_deg: -90
