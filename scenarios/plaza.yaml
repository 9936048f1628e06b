# An open plaza for the sim-to-real check of issue 13 (`crowdsight walkers`): about seq_eth's size
# (its tracks span 21 x 16.5 m) and crowding (6.2 people in view on average there; 8 walkers here),
# a few planter-sized obstacles, and walkers whose preferred speeds follow seq_eth's per-track mean
# speeds summarised by a normal distribution with robust estimates: N(median, IQR/1.349) of the 360
# tracks' mean speeds (0.4 s steps) = N(1.50, 0.26) m/s (scenarios/README.md, "plaza.yaml"), instead
# of the other scenarios' uniform 0.8-1.3 m/s. This is fitted on the recording the check compares
# with (in-sample); the published free-walking distribution N(1.34, 0.26) m/s (Helbing, Farkas &
# Vicsek, Nature 407, 2000, after Weidmann 1993) was used before. Goals are drawn at least 8 m apart
# (people cross the plaza). ORCA walkers sway (walker.orca.sway_deg, 4 deg over 1 s, chosen against
# seq_eth's turning angles on this scenario; scenarios/README.md, "ORCA's sway") and keep their
# obstacle half-planes for 1 s instead of 2 s (walker.orca.time_horizon_obstacle: the time to stop
# from the preferred speed at accel_max, 1.5 / 1.5 m/s^2; with 2 s they slowed near every planter and
# wall; scenarios/README.md, "ORCA's obstacle horizon on the plaza"; in-sample on seq_eth too).
name: plaza
seed: 0
dt: 0.05
duration: 60
world:
  min: [-10, -8]
  max: [10, 8]
  walls: true
obstacles:
  - random: {count: [3, 6], size: [0.6, 1.5], box_fraction: 0.5, keepout: 1.5, margin: 1.0}
people:
  - random: {count: 8, radius: 0.2, speed_normal: [1.50, 0.26], keepout: 0.8}
walker:
  goal_min_distance: 8.0
  orca: {sway_deg: 4.0, sway_time: 1.0, time_horizon_obstacle: 1.0}
robot:
  pose: [0, 0, 0]
  radius: 0.25
lidar: {rays: 360, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
