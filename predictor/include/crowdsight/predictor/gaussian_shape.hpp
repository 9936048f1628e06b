// Stage 3 — Gaussian shape of one noisy estimate (paper: covariance matrix, gradient m, rotation).
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>

namespace crowdsight::predictor {

/// Paper's `thresh`: 1.5 * avg_speed if avg_speed < 0.2 m/s, else 0.3; never below `floor` (ours, keeps C
/// positive definite for a person standing still).
double shape_thresh(double avg_speed, double floor = 1e-3);

/// Paper's initial covariance C = [[t, t/2], [t/2, t]] (elongated along y = x; eigenvalues 1.5t, 0.5t).
Eigen::Matrix2d base_covariance(double thresh);

/// Paper's gradient m = (vy_t - vy_{t-1}) / (vx_t - vx_{t-1}), +infinity when vx_t == vx_{t-1}.
/// As written, this is the slope of the velocity *change* (the acceleration direction), not of the velocity.
double gradient_m(const Eigen::Vector2d& v_prev, const Eigen::Vector2d& v_cur);

/// Paper's rotation angle: atan(m) + pi/4 - turn for front estimates, atan(m) - pi/4 for side estimates.
/// atan(+inf) = pi/2.
double rotation_angle(EstimateKind kind, double m, double turn);

/// C_rot = R(theta) C R(theta)^T, symmetrised.
Eigen::Matrix2d rotate_covariance(const Eigen::Matrix2d& c, double theta);

}  // namespace crowdsight::predictor
