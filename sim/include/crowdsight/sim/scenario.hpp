// A scenario: everything that defines an episode except the seed's random draws.
// Plain structs with defaults (Box2D's Def style). Loaded from YAML by scenario_loader.hpp only.
// The `predictor:` and `eval:` sections belong to their libraries (eval::Experiment, experiment.hpp).
// Units: metres, seconds, radians, m/s. World frame: x right, y up.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace crowdsight::sim {

using Vec2 = Eigen::Vector2d;

struct Bounds {
  Vec2 min{-5.0, -5.0};  ///< m, lower-left corner of the walkable world
  Vec2 max{5.0, 5.0};    ///< m, upper-right corner
  bool walls = true;     ///< add static walls along the bounds (they block people, not the LiDAR's range)
};

enum class ShapeType { Circle, Box, Polygon };

/// One static obstacle. Circle: center+radius. Box: center+half_extents+angle. Polygon: convex
/// vertices, counter-clockwise (a wall is a thin box; see scenarios/README.md).
struct ObstacleDef {
  ShapeType type = ShapeType::Circle;
  Vec2 center = Vec2::Zero();   ///< m
  double radius = 0.2;          ///< m (circle)
  Vec2 half_extents{0.2, 0.2};  ///< m (box)
  double angle = 0.0;           ///< rad (box)
  std::vector<Vec2> vertices;   ///< m, world frame (polygon, 3..8 vertices, convex)
  int group = -1;               ///< >= 0: consecutive parts with the same group are ONE obstacle (a map
                                ///< object decomposed into convex parts); -1: an obstacle of its own
  int line = 0;                 ///< YAML source line, for messages
  int source_index = -1;        ///< index in the YAML obstacles: list, for messages (-1: none)
};

/// Random obstacle generator: count in [count_min, count_max], each a circle or a box.
struct ObstacleGeneratorDef {
  int count_min = 0;
  int count_max = 0;
  double size_min = 0.3;        ///< m, diameter / side length lower bound
  double size_max = 0.8;        ///< m
  double box_fraction = 0.5;    ///< probability that a generated obstacle is a box (else circle)
  double keepout_radius = 1.0;  ///< m, no obstacle closer than this to the robot
  double margin = 0.3;          ///< m, min gap between generated obstacles and to the bounds
  int line = 0;
};

enum class GoalPolicy { RandomGoals, Waypoints };

/// One authored pedestrian.
struct PersonDef {
  Vec2 start = Vec2::Zero();  ///< m
  double radius = 0.2;        ///< m (40 cm footprint as in the paper)
  double speed = 1.0;         ///< m/s preferred speed; 0 = stationary occluder
  GoalPolicy goal_policy = GoalPolicy::RandomGoals;
  std::vector<Vec2> waypoints;  ///< m, visited in order (Waypoints policy)
  bool loop = true;             ///< restart the waypoint list at the end
  double jitter = 0.0;          ///< m, start and waypoints move uniformly within a disc of this
                                ///< radius, redrawn every seed (`jitter_m`; 0 = as authored)
  bool random_phase = false;    ///< start at a uniform random point along the waypoint path, redrawn
                                ///< every seed (`start_phase: random`; needs waypoints)
  int line = 0;
  int source_index = -1;  ///< index in the YAML people: list, for messages (-1: none)
};

/// Random pedestrian generator.
struct CrowdGeneratorDef {
  int count = 0;                ///< walking people
  int stationary_count = 0;     ///< people standing still (occluders)
  double radius = 0.2;          ///< m
  double speed_min = 0.8;       ///< m/s
  double speed_max = 1.3;       ///< m/s
  double speed_mean = 0.0;      ///< m/s, > 0: preferred speeds ~ N(speed_mean, speed_sd) instead
  double speed_sd = 0.0;        ///< m/s, truncated at +-3 sd (and >= 0.1 m/s)
  double keepout_radius = 0.8;  ///< m, no person starts closer than this to the robot
  int line = 0;
};

/// Which local model moves the walkers (scenarios/README.md, `walker.model`).
enum class WalkerModelKind {
  Reactive,     ///< the paper's reaction-based swerve model (sim/src/walker.hpp), the default
  SocialForce,  ///< Helbing & Molnar's social force model (sim/src/social_force.hpp)
  Orca          ///< optimal reciprocal collision avoidance, van den Berg et al. 2011 (sim/src/orca.hpp)
};

/// How walkers get to their goal (`walker.route`).
enum class RouteMode {
  Auto,      ///< straight for the reactive model (today's behaviour), astar for the others
  Straight,  ///< head straight for the goal (the local model alone)
  AStar      ///< follow a grid A* route over the static obstacles (sim/src/navigation_grid.hpp)
};

/// Social force model parameters (per unit mass: forces are accelerations). Defaults: see
/// scenarios/README.md (Helbing & Molnar 1995 form, Helbing et al. 2000 body/friction terms).
struct SocialForceDef {
  double tau = 0.5;                ///< s, relaxation time towards the desired velocity
  double a_people = 3.0;           ///< m/s^2, strength A of the person-person repulsion
  double b_people = 1.5;           ///< m, range B of the person-person repulsion
  double lambda = 0.2;             ///< anisotropy: weight of interactions behind (1 = isotropic)
  double a_obstacle = 2.0;         ///< m/s^2, strength of the obstacle repulsion
  double b_obstacle = 0.2;         ///< m, range of the obstacle repulsion
  double body_k = 1500.0;          ///< 1/s^2, body force k/m on overlap (1.2e5 kg/s^2 / 80 kg)
  double friction_kappa = 3000.0;  ///< 1/(m s), sliding friction kappa/m on overlap (2.4e5 / 80)
  double range = 2.0;              ///< m, interactions beyond this surface distance are ignored
  int max_neighbors = 10;          ///< nearest people considered
  double max_speed_factor = 1.3;   ///< speeds are capped at this times the preferred speed
  double jammed_a_people = 0.0;    ///< m/s^2, A while jammed (stuck event, not yet 0.5 m away)
};

/// ORCA parameters (van den Berg et al. 2011).
struct OrcaDef {
  double time_horizon = 2.0;           ///< s, horizon of the people's velocity obstacles
  double time_horizon_obstacle = 2.0;  ///< s, horizon of the static obstacles' constraints
  double neighbor_distance = 2.5;      ///< m, people (centres) farther than this are ignored
  int max_neighbors = 10;              ///< nearest people considered
  double personal_space = 0.1;         ///< m, extra gap kept between people (added to r_A + r_B)
  double max_speed_factor = 1.3;       ///< max speed = this times the preferred speed
  double accel_max = 1.5;              ///< m/s^2, the new velocity moves at most this much per second
  double jammed_time_horizon = 0.5;    ///< s, people's horizon while jammed (at most time_horizon)
  double jammed_personal_space = 0.0;  ///< m, personal_space while jammed (at most personal_space)
  double sway_deg = 0.0;               ///< deg, sd of the preferred direction's fluctuation (0 = off)
  double sway_time = 1.0;              ///< s, correlation time of that fluctuation
};

/// The walking model (see sim/walker.hpp; social_force.hpp, orca.hpp for the other models).
struct WalkerDef {
  WalkerModelKind model = WalkerModelKind::Reactive;  ///< local model
  RouteMode route = RouteMode::Auto;                  ///< global routing
  double route_cell = 0.1;                            ///< m, cell of the A* grid
  double route_clearance = 0.1;  ///< m, extra gap kept from obstacles (beyond the body radius) by routes
  double route_lookahead = 4.0;  ///< m, the route point walked to is the furthest visible one within this
  double stuck_time = 4.0;       ///< s without 0.3 m of progress towards the goal (or out of a 0.5 m
                                 ///< disc) => an escape goal (scenarios/README.md)
  SocialForceDef social_force;
  OrcaDef orca;
  double reaction_distance = 1.0;  ///< m, obstacles/people within this distance in front trigger a swerve
  double reaction_fov = 2.1;       ///< rad, full angle of the cone in which a walker perceives
  double repulsion_gain = 2.5;     ///< weight of the repulsion added to the unit goal direction
  double turn_rate_max = 6.0;      ///< rad/s, max heading change (a sudden but finite turn)
  double accel_max = 3.0;          ///< m/s^2, max change of speed
  double goal_tolerance = 0.3;     ///< m, a goal counts as reached within this distance
  double goal_min_distance = 3.0;  ///< m, random goals are drawn at least this far from the person
};

struct RobotDef {
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< m, m, rad (the start pose of a moving robot)
  double radius = 0.25;                ///< m, the robot body (a static disc: fixed by default)
  // --- a moving robot (issue 12): only when has_goal. A kinematic unicycle driven by (v, omega)
  // commands (World::set_robot_command); a kinematic Box2D body, so its contacts are recorded, not resolved.
  bool has_goal = false;        ///< `robot.goal` given: the robot moves (else it stays fixed)
  Vec2 goal = Vec2::Zero();     ///< m, world frame
  double goal_tolerance = 0.3;  ///< m, the goal counts as reached within this distance of the centre
  double v_max = 1.0;           ///< m/s, forward speed limit (no reversing: v in [0, v_max])
  double accel_max = 1.0;       ///< m/s^2, max |dv/dt|
  double omega_max = 1.5;       ///< rad/s, max |turn rate|
  double alpha_max = 4.0;       ///< rad/s^2, max |d omega/dt|
  int line = 0;                 ///< YAML source line of `robot`, for messages
  int goal_line = 0;            ///< YAML source line of `robot.goal`
};

struct LidarDef {
  int rays = 360;                  ///< number of rays over fov
  double fov = 6.283185307179586;  ///< rad (360 deg)
  double range_max = 3.0;          ///< m
  double rate_hz = 10.0;           ///< scans per second
  double noise_sigma = 0.0;        ///< m, Gaussian range noise (0 = exact)
};

struct TrackerDef {
  int min_hits = 2;             ///< rays that must hit a person for them to be tracked
  double position_noise = 0.0;  ///< m, Gaussian noise on reported positions
  double velocity_noise = 0.0;  ///< m/s, Gaussian noise on reported velocities
};

/// One sample of a recorded (real) pedestrian track.
struct TrackSample {
  double t = 0.0;                ///< s, on the scenario clock (recording time minus DatasetDef::start)
  Vec2 position = Vec2::Zero();  ///< m, world frame
  Vec2 velocity = Vec2::Zero();  ///< m/s (from the file, or finite differences; see dataset.hpp)
  int line = 0;                  ///< line in the source file, for messages (0: none)
};

/// A recorded person: replayed kinematically (not by the walker model). Samples sorted by t.
struct RecordedTrack {
  int id = 0;           ///< id in the source file (the person's id in the World is its index)
  double radius = 0.2;  ///< m, disc radius used for LiDAR and contact
  std::vector<TrackSample> samples;
};

enum class DatasetFormat { None, Ewap, Csv };

/// The `dataset:` section: replay recorded people instead of (or besides) simulated ones.
/// Loaded into Scenario::recorded / obstacles by sim::load_dataset (dataset.hpp); the map image of
/// an ewap dataset is decoded with libpng (read_png_gray).
struct DatasetDef {
  DatasetFormat format = DatasetFormat::None;
  std::string path;  ///< ewap: the sequence directory; csv: the tracks file `t,id,x,y[,vx,vy]`
  std::string map;   ///< ewap: obstacle image (default path/map.png; "none" = no map)
  double frame_rate =
      0.0;  ///< Hz, ewap: t = frame / frame_rate; 0 = fitted from the velocity columns (dataset.hpp)
  double start = -1.0;         ///< s, recording time that becomes t = 0 (< 0: the first sample)
  double person_radius = 0.2;  ///< m, disc radius of replayed people
  int map_threshold = -1;      ///< pixels > threshold are obstacles; -1: 127, and the map must be two-level
  int map_block_px = 2;        ///< map cells of block_px x block_px pixels are merged into boxes
  double reaction_turn_rate = 0.5;  ///< rad/s, replayed turning above this near something counts as reacting
  double reaction_distance = 2.0;   ///< m, ... "near": a surface this close inside walker.reaction_fov ahead
  bool label_reactions =
      true;                  ///< derive PersonState.reacting for replayed people (World; see eval/README.md)
  bool auto_bounds = false;  ///< no `world:` given: bounds from the data (+1 m), no walls
  bool whole_recording = false;  ///< no `duration:` given: play the whole recording
  bool resolved = false;         ///< tracks and map have been loaded into the scenario
  double frame_rate_used = 0.0;  ///< Hz, set by load_dataset: the rate the tracks were read with
  std::vector<std::string>
      notes;  ///< set by load_dataset: how the data was read, warnings (printed by replay)
  int line = 0;
};

struct Scenario {
  std::string name;  ///< from the file name unless given
  std::string path;  ///< file the scenario came from ("" if built in code)
  Bounds bounds;
  std::vector<ObstacleDef> obstacles;
  std::vector<ObstacleGeneratorDef> obstacle_generators;
  std::vector<PersonDef> people;
  std::vector<CrowdGeneratorDef> crowd_generators;
  WalkerDef walker;
  RobotDef robot;
  LidarDef lidar;
  TrackerDef tracker;
  double dt = 0.05;                     ///< s, physics step (the LiDAR rate must be a divisor of 1/dt)
  double duration = 60.0;               ///< s, episode length
  std::uint64_t seed = 0;               ///< default seed (batch overrides it)
  DatasetDef dataset;                   ///< the `dataset:` section (format None = pure simulation)
  std::vector<RecordedTrack> recorded;  ///< replayed people, ids after the simulated ones (World)
};

}  // namespace crowdsight::sim
