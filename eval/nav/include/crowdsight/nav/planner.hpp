// A dynamic-window local planner (issue 12): samples (v, omega) commands reachable within one control
// period, rolls each out at constant command and scores it by goal progress, clearance from the LiDAR's
// returns and from the tracked people (constant-velocity extrapolation) and, when given, a costmap layer
// in nav2 cost values (predictor/costmap.hpp). The protocol is eval/README.md "Navigation".
#pragma once

#include <crowdsight/nav/distance_grid.hpp>
#include <crowdsight/nav/goal_field.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/types.hpp>

#include <span>
#include <vector>

namespace crowdsight::nav {

struct PlannerDef {
  // --- robot (copied from the scenario's robot:) ---
  double robot_radius = 0.25;   ///< m
  double v_max = 1.0;           ///< m/s
  double accel_max = 1.0;       ///< m/s^2
  double omega_max = 1.5;       ///< rad/s
  double alpha_max = 4.0;       ///< rad/s^2
  double goal_tolerance = 0.3;  ///< m
  double control_period = 0.1;  ///< s, time a command is held (1 / LiDAR rate)
  // --- sampling ---
  int v_samples = 6;             ///< speeds over the dynamic window (>= 2)
  int omega_samples = 11;        ///< turn rates over the dynamic window (>= 2; odd keeps omega = 0)
  double horizon_s = 2.0;        ///< s, rollout length
  double step_s = 0.1;           ///< s, rollout integration step
  double grid_resolution = 0.1;  ///< m, distance grid of the LiDAR returns (soft clearance term)
  double person_radius = 0.2;    ///< m, assumed radius of a tracked person
  double safety_margin = 0.1;    ///< m, added to the radii for the collision test
  double brake_time_s = 0.6;     ///< s, a rollout colliding later than v/accel_max + this is still admissible
                                 ///< (the robot can stop before; it is penalised by w_collision)
  // --- score weights (tuned on seeds 0-79 of scenarios/nav_*.yaml; eval/README.md) ---
  double w_progress = 1.0;
  double w_heading = 0.25;
  double w_clearance = 0.4;
  double clearance_scale = 0.5;  ///< m
  double w_people = 2.0;
  double people_scale = 0.8;  ///< m
  double w_costmap = 1.0;
  double w_lethal = 3.0;
  double w_speed = 0.1;
  double w_collision = 3.0;  ///< x (1 - t_collision / horizon) for a rollout that collides late
};

struct PlannerInput {
  predictor::Pose2 pose;
  double v = 0.0, omega = 0.0;  ///< current speed and turn rate
  Vec2 goal = Vec2::Zero();
  std::span<const Vec2> returns;              ///< LiDAR returns, world frame (scan_points)
  std::span<const predictor::Track> people;   ///< tracked people, world frame
  const predictor::Costmap* layer = nullptr;  ///< optional costmap layer (nullptr = off)
  const GoalField* route = nullptr;  ///< optional navigation function (nullptr = straight-line distance)
};

struct Rollout {
  double v = 0.0, omega = 0.0;          ///< the sampled command
  std::vector<predictor::Pose2> poses;  ///< after each step (horizon / step poses)
  bool admissible = false;
  double score = 0.0;
  double min_clearance = 0.0;   ///< m, robot surface to the nearest return over the rollout
  double min_people_gap = 0.0;  ///< m, robot surface to the nearest extrapolated person surface
  double collision_time = 0.0;  ///< s, first step in collision (infinity = none within the horizon)
};

struct Command {
  double v = 0.0, omega = 0.0;
  int chosen = -1;  ///< index in rollouts(), -1 = fallback (no admissible rollout or at the goal)
};

class Planner {
 public:
  explicit Planner(const PlannerDef& def = {});
  Command plan(const PlannerInput& in);
  const std::vector<Rollout>& rollouts() const { return rollouts_; }
  const PlannerDef& def() const { return def_; }

 private:
  PlannerDef def_;
  std::vector<Rollout> rollouts_;
  DistanceGrid grid_;
};

/// Value (0..255) of the layer's cell containing p; 0 outside the layer.
std::uint8_t layer_cost(const predictor::Costmap& map, const Vec2& p);
/// Highest layer value under a robot of `radius` at p: its centre and 8 points on its rim (the rollout's
/// footprint cost; the layer itself is not inflated).
std::uint8_t footprint_cost(const predictor::Costmap& map, const Vec2& p, double radius);

}  // namespace crowdsight::nav
