// Stage 5 — Kalman fusion of noisy estimates into fused obstacles. State (paper):
//   x = [dt, cxx, cxy, cyx, cyy, x, y]   (dt = absolute expected-occupancy time, c = Gaussian shape)
// Prediction step: P += Q, state unchanged. Correction: each kept estimate is gated to the nearest fused
// obstacle within gate_radius_m (nanoflann KD-tree over the fused means at the start of the frame) and
// fused with H = I and R scaled by scale = C1 - exp(-C2 dt^2). Unmatched estimates are clustered (same
// gate) into new obstacles with ids from a monotonic counter.
#pragma once

#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace crowdsight::predictor {

using FusionState = Eigen::Matrix<double, 7, 1>;
using FusionCov = Eigen::Matrix<double, 7, 7>;

/// Paper's covariance scaler: scale = c1 - exp(-c2 * dt^2).
double timestamp_scale(double dt, double c1, double c2);

/// z = [timestamp, cxx, cxy, cyx, cyy, x, y] of an estimate.
FusionState measurement_of(const Estimate& e);

/// R = scale(timestamp - now) * blockdiag(measurement_time_var_s2, measurement_shape_var * I4, C_rot).
FusionCov measurement_noise(const Estimate& e, double now, const PredictorDef& def);

/// The position block of measurement_noise(e, now, def): scale(timestamp - now) * C_rot.
Eigen::Matrix2d position_noise(const Estimate& e, double now, const PredictorDef& def);

/// Squared Mahalanobis distance d^T s^-1 d; +inf when s is not positive definite.
double mahalanobis2(const Eigen::Vector2d& d, const Eigen::Matrix2d& s);

/// Q = process_noise * frame_dt * scale(max(timestamp - now, 0)) * I7 (ours: the paper scales the process
/// noise "according to the timestamp" without a formula; we reuse its scaler).
FusionCov process_noise(const FusionState& x, double now, double frame_dt, const PredictorDef& def);

/// One Kalman correction with H = I (Joseph form, symmetrised): returns false (state untouched) if the
/// innovation covariance is not positive definite or the result is not finite.
bool kalman_correct(FusionState& x, FusionCov& p, const FusionState& z, const FusionCov& r);

/// Corroboration rule (PredictorDef::confirm_min_people / confirm_min_frames): true when `p` has at least
/// confirm_min_people distinct supporting people or at least confirm_min_frames support frames (a
/// condition set to 0 is off; both off = always true).
bool corroborated(const Prediction& p, const PredictorDef& def);

/// Nearest neighbour within a radius over a fixed set of 2-D points (wraps a nanoflann KD-tree).
class PointIndex {
 public:
  PointIndex();
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;
  void build(std::span<const Eigen::Vector2d> points);
  /// Index of the nearest point within `radius` (m, not squared) of q, or -1.
  int nearest_within(const Eigen::Vector2d& q, double radius) const;
  /// All points within `radius` (m) of q, sorted by distance.
  void within(const Eigen::Vector2d& q, double radius, std::vector<int>& out) const;

 private:
  struct Impl;
  Impl* impl_;
};

/// The set of fused obstacles. Predictions are kept sorted by id.
class Fusion {
 public:
  /// Prediction step for every obstacle (frame_dt = time since the previous frame).
  void predict(double now, double frame_dt, const PredictorDef& def);
  /// Correction with this frame's kept estimates. With def.enable_fusion = false every estimate becomes
  /// its own new obstacle.
  void correct(std::span<const Estimate> kept, double now, const PredictorDef& def);
  /// Each estimate becomes an obstacle of its own, gated into nothing (PredictorDef::recently_seen Alone;
  /// call after correct(), so this frame's other estimates are not gated into them either).
  void add_alone(std::span<const Estimate> alone, double now, const PredictorDef& def);
  /// Drops obstacles whose last support is older than retention_s (if enable_decay and not
  /// retain_until_cleared; one person's front obstacle window_s with single_support_window_retention), caps
  /// the count at max_predictions (oldest support first), and refreshes every cost.
  /// Returns how many obstacles it dropped.
  std::size_t decay(double now, const PredictorDef& def);

  /// Drops every obstacle i with drop[i] != 0 (drop.size() == predictions().size()); order is kept.
  void drop(const std::vector<char>& drop) { erase_if_flagged(drop); }

  const std::vector<Prediction>& predictions() const { return predictions_; }
  std::span<const FusionState> states() const { return states_; }
  std::span<const FusionCov> covariances() const { return covs_; }
  void clear();

 private:
  void create(const Estimate& e, double now, const PredictorDef& def);
  void fuse_into(std::size_t i, const Estimate& e, double now, const PredictorDef& def);
  void sync(std::size_t i);               ///< Prediction i from its filter state, covariance and moments
  void sync_time_and_cov(std::size_t i);  ///< only its timestamp and covariance (what predict() changes)
  void erase_if_flagged(const std::vector<char>& drop);

  std::vector<Prediction> predictions_;
  std::vector<FusionState> states_;
  std::vector<FusionCov> covs_;
  /// Earliest occupancy time among the estimates of each obstacle's latest support frame
  /// (PredictorDef::fresh_occupancy_time); Prediction::timestamp when fresh_time_ is set.
  std::vector<double> fresh_;
  /// Time of each obstacle's last *counted* support frame: a frame counts toward support_frames when it is
  /// at least PredictorDef::reference_step_s after it (every distinct frame when the step is 0).
  std::vector<double> counted_;
  /// Witness moments per obstacle (Prediction::spread): positions relative to the first estimate's (no
  /// cancellation far from the origin), their sum and sum of outer products.
  struct Moments {
    Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
    void add(const Eigen::Vector2d& z) {
      const Eigen::Vector2d d = z - anchor;
      sum += d;
      sum2 += d * d.transpose();
    }
  };
  std::vector<Moments> moments_;
  bool fresh_time_ = false;
  std::uint64_t next_id_ = 1;
  PointIndex index_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::size_t> gated_;          ///< obstacle index of each point_ of the gating step
  std::vector<Eigen::Matrix2d> gated_cov_;  ///< their position covariances (gate_mahalanobis)
  std::vector<const Estimate*> unmatched_;
  std::vector<int> scratch_;
};

}  // namespace crowdsight::predictor
