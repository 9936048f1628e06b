// The reaction-based walking model (private to sim/). People head straight for their goal and do
// not plan; what they perceive within WalkerDef::reaction_distance inside the forward cone
// WalkerDef::reaction_fov pushes them away:
//
//   w_k   = (1 - d_k / R)^kRepulsionExponent        d_k: distance from the walker's centre to the
//                                                    nearest surface point s_k, R: reaction_distance
//   rep   = sum_k w_k * (n_k + a_k * l_k)            n_k: unit vector from s_k to the walker
//                                                    a_k = max(0, -n_k . heading): how head-on it is
//                                                    l_k: unit lateral, away from the side s_k is on
//                                                    (exactly ahead: keep the previous side, else right)
//   dir   = normalize(goal_dir + repulsion_gain * rep), minus its component into anything closer
//           than kContactMargin (gap), whatever its bearing
//
// The heading turns towards dir by at most turn_rate_max * dt, the speed towards the preferred
// speed (scaled down while the turn still needed is large) by at most accel_max * dt.
#pragma once

#include <crowdsight/sim/scenario.hpp>

#include <vector>

namespace crowdsight::sim::detail {

/// Exponent p of the repulsion weight (1 - d/R)^p (1 = linear; larger = later, sharper swerves).
inline constexpr double kRepulsionExponent = 1.0;
/// Gap (m) below which a walker stops moving into anything it touches, in or out of its cone: it
/// slides along instead (what keeps the swerve from grazing the obstacle it passes).
inline constexpr double kContactMargin = 0.12;
/// Lowest fraction of the preferred speed kept while turning sharply.
inline constexpr double kMinTurnSpeedFraction = 0.4;

/// Something a walker perceives this step.
struct Percept {
  Vec2 surface = Vec2::Zero();  ///< m, nearest surface point of the perceived body
  int obstacle = -1;            ///< obstacle id (or -1)
  int person = -1;              ///< person id (or -1); both -1 = the robot
};

struct WalkerState {
  Vec2 heading{1.0, 0.0};  ///< unit vector (kept as a vector: no trigonometry per step)
  double speed = 0.0;      ///< m/s
  int side = 0;            ///< lateral side of the last head-on swerve: +1 left, -1 right, 0 none yet
};

struct WalkerOutput {
  bool reacting = false;
  int reacting_to_obstacle = -1;
  int reacting_to_person = -1;
};

/// Per-scenario constants of the model (trigonometry done once).
struct WalkerModel {
  WalkerModel() = default;
  WalkerModel(const WalkerDef& def, double dt);
  WalkerDef def;
  double dt = 0.05;         ///< s
  double cos_half_fov = 0;  ///< cos(reaction_fov / 2)
  double sin_half_fov = 0;
  double cos_turn = 1;  ///< cos(turn_rate_max * dt)
  double sin_turn = 0;
};

/// One step of the model: updates `state` (heading, speed) from the walker's position, goal,
/// preferred speed and what it perceives.
WalkerOutput walker_step(const WalkerModel& model, const Vec2& position, double radius, const Vec2& goal,
                         double preferred_speed, const std::vector<Percept>& percepts, WalkerState& state);

}  // namespace crowdsight::sim::detail
