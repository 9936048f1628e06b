#include <crowdsight/eval/baseline.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::eval {

LidarMemoryBaseline::LidarMemoryBaseline(const sim::Bounds& bounds, double range_max,
                                         const LidarMemoryDef& def)
    : def_(def), range_max_(range_max) {
  const double pad = 1.0;
  x0_ = bounds.min.x() - pad;
  y0_ = bounds.min.y() - pad;
  nx_ = static_cast<int>(std::ceil((bounds.max.x() - bounds.min.x() + 2 * pad) / def_.cell));
  ny_ = static_cast<int>(std::ceil((bounds.max.y() - bounds.min.y() + 2 * pad) / def_.cell));
  id_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  since_.assign(id_.size(), 0.0);
  last_hit_.assign(id_.size(), 0.0);
  last_person_.assign(id_.size(), -1);
}

int LidarMemoryBaseline::cell_index(double x, double y) const {
  const int i = static_cast<int>(std::floor((x - x0_) / def_.cell));
  const int j = static_cast<int>(std::floor((y - y0_) / def_.cell));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
  return j * nx_ + i;
}

const std::vector<predictor::Prediction>& LidarMemoryBaseline::update(double time,
                                                                      const predictor::Pose2& robot,
                                                                      const predictor::Scan& scan,
                                                                      std::span<const sim::RayHit> hits) {
  const std::size_t n = scan.ranges.size();
  const double a0 = robot.yaw + scan.angle_min;
  if (cos_.size() != n || cached_angle_ != a0 || cached_inc_ != scan.angle_increment) {
    cos_.resize(n);
    sin_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double a = a0 + static_cast<double>(k) * scan.angle_increment;
      cos_[k] = std::cos(a);
      sin_[k] = std::sin(a);
    }
    cached_angle_ = a0;
    cached_inc_ = scan.angle_increment;
  }
  // Clear along every ray first, then mark every endpoint, so one ray cannot erase another's hit.
  for (std::size_t k = 0; k < n; ++k) {
    const double r = scan.ranges[k];
    if (!std::isfinite(r) || !scan.is_return(k)) continue;  // NaN, 0 or below range_min: no measurement
    const double c = cos_[k], s = sin_[k];
    const double free_to = r < scan.range_max ? r - def_.free_margin : r;
    for (double t = 0.5 * def_.cell; t < free_to; t += 0.5 * def_.cell) {
      const int idx = cell_index(robot.x + t * c, robot.y + t * s);
      if (idx >= 0) id_[static_cast<std::size_t>(idx)] = 0;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double r = scan.ranges[k];
    if (!std::isfinite(r) || !scan.is_return(k) || r >= scan.range_max) continue;
    const int idx = cell_index(robot.x + r * cos_[k], robot.y + r * sin_[k]);
    if (idx < 0) continue;
    const auto u = static_cast<std::size_t>(idx);
    if (id_[u] == 0) {
      id_[u] = next_id_++;
      since_[u] = time;
    }
    last_hit_[u] = time;
    last_person_[u] = k < hits.size() && hits[k].kind == sim::HitKind::Person ? hits[k].id : -1;
  }
  out_.clear();
  const int i0 = std::max(0, static_cast<int>(std::floor((robot.x - range_max_ - x0_) / def_.cell)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((robot.x + range_max_ - x0_) / def_.cell)));
  const int j0 = std::max(0, static_cast<int>(std::floor((robot.y - range_max_ - y0_) / def_.cell)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((robot.y + range_max_ - y0_) / def_.cell)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const auto idx = static_cast<std::size_t>(j * nx_ + i);
      if (id_[idx] == 0 || !(time - last_hit_[idx] < def_.forget_s)) continue;  // forgotten
      const Eigen::Vector2d c{x0_ + (i + 0.5) * def_.cell, y0_ + (j + 0.5) * def_.cell};
      if ((c - Eigen::Vector2d(robot.x, robot.y)).norm() > range_max_) continue;
      predictor::Prediction p;
      p.id = id_[idx];
      p.mean = c;
      p.cov = Eigen::Matrix2d::Identity() * (def_.cell * def_.cell / 12.0);
      p.timestamp = time;
      p.cost = 1.0;
      p.first_seen = since_[idx];
      p.last_support = time;
      // The person whose return last hit the cell (ground truth): their own evidence, as a swerve is a
      // prediction's (eval/README.md sections 3, 4, 10).
      if (last_person_[idx] >= 0) p.supporting_tracks.assign(1, last_person_[idx]);
      out_.push_back(std::move(p));
    }
  return out_;
}

void LidarMemoryBaseline::scores(const predictor::CostmapDef& w, double time, std::vector<std::uint8_t>& out,
                                 int exclude_person, bool past_only) const {
  out.assign(static_cast<std::size_t>(w.width) * static_cast<std::size_t>(w.height), 0);
  for (int r = 0; r < w.height; ++r) {
    const int j = static_cast<int>(std::floor((w.origin_y + (r + 0.5) * w.resolution - y0_) / def_.cell));
    if (j < 0 || j >= ny_) continue;
    for (int c = 0; c < w.width; ++c) {
      const int i = static_cast<int>(std::floor((w.origin_x + (c + 0.5) * w.resolution - x0_) / def_.cell));
      if (i < 0 || i >= nx_) continue;
      const auto idx = static_cast<std::size_t>(j * nx_ + i);
      if (id_[idx] == 0 || (exclude_person >= 0 && last_person_[idx] == exclude_person)) continue;
      const double age = time - last_hit_[idx];
      if (!(age < def_.forget_s) || (past_only && !(age > 0.0))) continue;
      out[static_cast<std::size_t>(r) * static_cast<std::size_t>(w.width) + static_cast<std::size_t>(c)] =
          static_cast<std::uint8_t>(std::clamp(std::lround(254.0 * (1.0 - age / def_.forget_s)), 0L, 254L));
    }
  }
}

}  // namespace crowdsight::eval
