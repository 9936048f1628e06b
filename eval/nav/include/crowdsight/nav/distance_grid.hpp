// Distance to the nearest LiDAR return on a local grid (chamfer 3-4 transform): one lookup per
// rollout step instead of a loop over every return.
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <span>
#include <vector>

namespace crowdsight::nav {

using Vec2 = Eigen::Vector2d;

/// World-frame points of the returns of `scan` taken at `pose` (rays at range_max hit nothing: skipped).
void scan_points(const predictor::Pose2& pose, const predictor::Scan& scan, std::vector<Vec2>& out);

class DistanceGrid {
 public:
  /// Square window of half-size `half_extent` (m) centred on `center`, cells of `resolution` (m).
  /// Distances saturate at `max_distance` (m).
  void build(const Vec2& center, double half_extent, double resolution, std::span<const Vec2> points,
             double max_distance, double bucket = 0.5);
  /// Approximate distance (m) from p to the nearest point (max_distance outside the window / none); it
  /// errs low by up to a cell diagonal (quantisation) and high by the chamfer metric's <= 8 %.
  double distance(const Vec2& p) const;
  /// Exact distance from p to the nearest point if it is closer than `bucket` (m, the bucket size given
  /// to build), else `bucket`. For the collision test.
  double near_distance(const Vec2& p) const;

 private:
  Vec2 origin_ = Vec2::Zero();
  double res_ = 0.05, max_ = 1.0;
  int n_ = 0;
  std::vector<float> d_;
  // Points bucketed (counting sort) in cells of bucket_ m over the same window.
  double bucket_ = 0.5;
  int nb_ = 0;
  std::vector<std::size_t> start_;
  std::vector<Vec2> items_;
};

}  // namespace crowdsight::nav
