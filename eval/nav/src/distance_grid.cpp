#include <crowdsight/nav/distance_grid.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::nav {

void scan_points(const predictor::Pose2& pose, const predictor::Scan& scan, std::vector<Vec2>& out) {
  out.clear();
  const double c0 = std::cos(pose.yaw), s0 = std::sin(pose.yaw);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(r < scan.range_max - 1e-6) || !scan.is_return(i)) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double ca = std::cos(a), sa = std::sin(a);
    // rotate the robot-frame direction by the pose's yaw
    out.emplace_back(pose.x + r * (c0 * ca - s0 * sa), pose.y + r * (s0 * ca + c0 * sa));
  }
}

void DistanceGrid::build(const Vec2& center, double half_extent, double resolution,
                         std::span<const Vec2> points, double max_distance, double bucket) {
  res_ = resolution;
  max_ = max_distance;
  n_ = std::max(1, static_cast<int>(std::ceil(2.0 * half_extent / resolution)));
  origin_ = center - Vec2(half_extent, half_extent);
  const float big = static_cast<float>(max_distance);
  d_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_), big);
  bucket_ = bucket;
  nb_ = std::max(1, static_cast<int>(std::ceil(2.0 * half_extent / bucket)));
  start_.assign(static_cast<std::size_t>(nb_) * static_cast<std::size_t>(nb_) + 1, 0);
  auto bucket_of = [&](const Vec2& p) -> long {
    const int bx = static_cast<int>(std::floor((p.x() - origin_.x()) / bucket_));
    const int by = static_cast<int>(std::floor((p.y() - origin_.y()) / bucket_));
    if (bx < 0 || by < 0 || bx >= nb_ || by >= nb_) return -1;
    return static_cast<long>(by) * nb_ + bx;
  };
  for (const Vec2& p : points)
    if (const long b = bucket_of(p); b >= 0) ++start_[static_cast<std::size_t>(b) + 1];
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  items_.resize(start_.back());
  {
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (const Vec2& p : points)
      if (const long b = bucket_of(p); b >= 0) items_[fill[static_cast<std::size_t>(b)]++] = p;
  }
  // Seed: exact distance from each occupied cell's centre to its point (sub-cell accuracy).
  for (const Vec2& p : points) {
    const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / res_));
    const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / res_));
    if (cx < 0 || cy < 0 || cx >= n_ || cy >= n_) continue;
    d_[static_cast<std::size_t>(cy) * n_ + cx] = 0.0f;
  }
  // Chamfer 3-4 (distances in cells x 1, diagonal sqrt 2), forward and backward passes.
  const float a = static_cast<float>(res_), b = static_cast<float>(res_ * std::sqrt(2.0));
  auto at = [&](int x, int y) -> float& { return d_[static_cast<std::size_t>(y) * n_ + x]; };
  for (int y = 0; y < n_; ++y)
    for (int x = 0; x < n_; ++x) {
      float v = at(x, y);
      if (v == 0.0f) continue;
      if (x > 0) v = std::min(v, at(x - 1, y) + a);
      if (y > 0) {
        v = std::min(v, at(x, y - 1) + a);
        if (x > 0) v = std::min(v, at(x - 1, y - 1) + b);
        if (x + 1 < n_) v = std::min(v, at(x + 1, y - 1) + b);
      }
      at(x, y) = v;
    }
  for (int y = n_ - 1; y >= 0; --y)
    for (int x = n_ - 1; x >= 0; --x) {
      float v = at(x, y);
      if (v == 0.0f) continue;
      if (x + 1 < n_) v = std::min(v, at(x + 1, y) + a);
      if (y + 1 < n_) {
        v = std::min(v, at(x, y + 1) + a);
        if (x + 1 < n_) v = std::min(v, at(x + 1, y + 1) + b);
        if (x > 0) v = std::min(v, at(x - 1, y + 1) + b);
      }
      at(x, y) = std::min(v, big);
    }
}

double DistanceGrid::near_distance(const Vec2& p) const {
  double best2 = bucket_ * bucket_;
  const int bx = static_cast<int>(std::floor((p.x() - origin_.x()) / bucket_));
  const int by = static_cast<int>(std::floor((p.y() - origin_.y()) / bucket_));
  for (int y = std::max(0, by - 1); y <= std::min(nb_ - 1, by + 1); ++y)
    for (int x = std::max(0, bx - 1); x <= std::min(nb_ - 1, bx + 1); ++x) {
      const std::size_t b = static_cast<std::size_t>(y) * nb_ + x;
      for (std::size_t k = start_[b]; k < start_[b + 1]; ++k)
        best2 = std::min(best2, (items_[k] - p).squaredNorm());
    }
  return std::sqrt(best2);
}

double DistanceGrid::distance(const Vec2& p) const {
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / res_));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / res_));
  if (cx < 0 || cy < 0 || cx >= n_ || cy >= n_) return max_;
  // Cell centres stand for the query and for the return: subtract a cell diagonal (both half-diagonals).
  return std::max(0.0,
                  static_cast<double>(d_[static_cast<std::size_t>(cy) * n_ + cx]) - std::sqrt(2.0) * res_);
}

}  // namespace crowdsight::nav
