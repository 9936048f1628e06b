// Stage 2 — noisy estimates: front obstacle (avoided region) and side obstacles (instantaneous centre
// of zero velocity and its mirror) from one person's reaction. Shapes come from gaussian_shape.hpp.
#pragma once

#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/track_window.hpp>
#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <vector>

namespace crowdsight::predictor {

/// Everything the paper's formulas read from a window (t = newest sample, t-1 = the one before).
struct ReactionInput {
  int track_id = -1;
  double now = 0.0;                                         ///< s
  Eigen::Vector2d position = Eigen::Vector2d::Zero();       ///< m, pos_t
  Eigen::Vector2d prev_position = Eigen::Vector2d::Zero();  ///< m, pos_{t-1}
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();       ///< m/s, v_t
  Eigen::Vector2d prev_velocity = Eigen::Vector2d::Zero();  ///< m/s, v_{t-1}
  Eigen::Vector2d direction =
      Eigen::Vector2d::Zero();  ///< m/s, velocity used for alpha/beta (velocity_source)
  double turn = 0.0;            ///< rad, signed turning angle used by the formulas (turn_source)
  double step_turn =
      0.0;  ///< rad, signed turning angle of the last step (theta_turning in the front rotation)
  double avg_speed = 0.0;    ///< m/s
  double net_turn = 0.0;     ///< rad, net signed turn over the window (v2 side radius)
  double path_length = 0.0;  ///< m, path length over the window (v2 side radius)
};

/// The reaction range for this input: avg_speed * reaction_time_s if reaction_time_s > 0, else
/// max_reaction_range_m (0 = unlimited, returned as +inf).
double reaction_range(const ReactionInput& in, const PredictorDef& def);

/// Builds the formulas' input from a window with at least 2 samples (returns false otherwise).
bool make_reaction_input(const TrackWindow& window, int track_id, const PredictorDef& def,
                         ReactionInput& out);

/// Paper: relative_position = |obstacle_clearance / (tan(turning_angle) + eps)|.
double front_relative_position(double obstacle_clearance, double turn, double eps);
/// Paper: radius = d_S / (turning_angle + eps) (signed; the mirror pair makes the sign irrelevant).
double side_radius(double d_s, double turn, double eps);

/// Appends the front estimate (if enable_front) and the two side estimates (if enable_side).
/// Estimates whose mean or covariance would not be finite are not produced.
void noisy_estimates(const ReactionInput& in, const PredictorDef& def, std::vector<Estimate>& out);

}  // namespace crowdsight::predictor
