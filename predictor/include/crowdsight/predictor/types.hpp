// Plain data exchanged with the predictor. World frame: x right, y up, metres; angles in radians,
// counter-clockwise from +x; times in seconds on the caller's clock.
#pragma once

#include <crowdsight/sensor_types.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace crowdsight::predictor {

// The sensor types are shared with the simulator (crowdsight/sensor_types.hpp).
using crowdsight::Pose2;
using crowdsight::Scan;
using crowdsight::Track;

/// Which noisy model produced an estimate.
enum class EstimateKind : std::uint8_t { Front = 0, Side = 1 };

/// A single noisy estimate from one person's reaction (paper: "noisy prediction model").
struct Estimate {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();     ///< m, world frame
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();  ///< m^2, rotated covariance C_rot
  double timestamp = 0.0;  ///< s, absolute time at which the region is expected to be occupied
  double created = 0.0;    ///< s, frame time at which the estimate was made
  EstimateKind kind = EstimateKind::Front;
  int source_track = -1;  ///< id of the person whose motion produced it
};

/// A fused obstacle prediction: the predictor's output.
struct Prediction {
  std::uint64_t id = 0;                            ///< stable while the obstacle lives
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  ///< m, world frame
  Eigen::Matrix2d cov =
      Eigen::Matrix2d::Identity();  ///< m^2, symmetric positive definite (filter uncertainty
                                    ///< of the mean: the position block of the Kalman P)
  Eigen::Matrix2d shape = Eigen::Matrix2d::Identity();  ///< m^2, fused Gaussian shape (state terms cxx..cyy)
  double timestamp = 0.0;                               ///< s, absolute expected-occupancy time
  double cost = 1.0;                                    ///< in [PredictorDef::cost_min, 1]; 1 = occupied now
  EstimateKind kind = EstimateKind::Front;              ///< kind of the estimate that created it
  std::vector<int> supporting_tracks;  ///< ids of the people whose motion supports it (sorted)
  int fused_count = 1;                 ///< number of estimates fused into it
  double first_seen = 0.0;             ///< s, time the obstacle was created
  double last_support = 0.0;           ///< s, time of the last fused estimate
  int support_frames = 1;              ///< frames with an estimate, counted reference_step_s apart
  bool confirmed = true;  ///< corroborated (PredictorDef::confirm_min_*); only confirmed ones are output
  /// m^2, where its witnesses put it: the mean outer product (1/n) sum_k (z_k - mean)(z_k - mean)^T of the
  /// positions z_k of the n estimates fused into it, about the current mean (0 for one estimate). Unlike
  /// `cov` (the uncertainty of the mean given the estimates) it does not shrink as estimates agree less
  /// than their noise says. The costmap adds it (CostmapDef::draw_spread).
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
};

}  // namespace crowdsight::predictor
