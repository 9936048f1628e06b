#include <crowdsight/predictor/visible_space.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowdsight::predictor {

void VisibleSpace::build(const Scan& scan, const Pose2& robot, std::span<const Track> tracks) {
  scan_ = &scan;
  rays_ok_ = !scan.ranges.empty() && std::isfinite(scan.angle_increment) && scan.angle_increment != 0.0 &&
             std::isfinite(scan.angle_min) && std::isfinite(scan.range_max) && scan.range_max > 0.0;
  full_circle_ = rays_ok_ && std::fabs(scan.angle_increment) * static_cast<double>(scan.ranges.size()) >
                                 2.0 * std::numbers::pi - 1.5 * std::fabs(scan.angle_increment);
  // The bearing is known modulo a turn: nearest_ray takes the index nearest the scan's middle ray.
  turn_rays_ = rays_ok_ ? 2.0 * std::numbers::pi / std::fabs(scan.angle_increment) : 0.0;
  mid_ray_ = rays_ok_ ? 0.5 * static_cast<double>(scan.ranges.size() - 1) : 0.0;
  robot_ = robot;
  tracks_ = tracks;
  points_.clear();
  by_id_.clear();
  for (const Track& t : tracks) {
    by_id_.emplace_back(t.id, static_cast<int>(points_.size()));
    points_.push_back(t.position);
  }
  std::sort(by_id_.begin(), by_id_.end());
  lo_ = hi_ = Eigen::Vector2d::Zero();
  if (!points_.empty()) {
    lo_ = hi_ = points_.front();
    for (const Eigen::Vector2d& q : points_) {
      lo_ = lo_.cwiseMin(q);
      hi_ = hi_.cwiseMax(q);
    }
  }
  index_.build(points_);
}

bool VisibleSpace::supporter_within(const Prediction& p, double radius) const {
  if (points_.empty() || !(radius > 0.0)) return false;
  const Eigen::Vector2d& m = p.mean;
  if (m.x() < lo_.x() - radius || m.x() > hi_.x() + radius || m.y() < lo_.y() - radius ||
      m.y() > hi_.y() + radius)
    return false;
  for (int id : p.supporting_tracks) {
    const auto it = std::lower_bound(by_id_.begin(), by_id_.end(), std::pair<int, int>{id, -1});
    // A duplicate id is a tracker error the histories skip; any of its entries counts.
    for (auto j = it; j != by_id_.end() && j->first == id; ++j)
      if ((points_[static_cast<std::size_t>(j->second)] - m).norm() < radius) return true;
  }
  return false;
}

std::optional<long> VisibleSpace::nearest_ray(const Eigen::Vector2d& d) const {
  double centre = (std::atan2(d.y(), d.x()) - robot_.yaw - scan_->angle_min) / scan_->angle_increment;
  // A degenerate scan (a tiny increment, a huge yaw) must not overflow the ray index arithmetic.
  if (!std::isfinite(centre) || std::fabs(centre) > 1e15) return std::nullopt;
  // The turn nearest the middle ray, so that a scan narrower than 360 deg finds its rays whatever the yaw
  // (a full circle wraps in ray_at anyway).
  centre -= std::floor((centre - mid_ray_) / turn_rays_ + 0.5) * turn_rays_;
  if (!std::isfinite(centre) || std::fabs(centre) > 1e15) return std::nullopt;
  return std::lround(centre);
}

long VisibleSpace::ray_at(long k) const {
  const auto n = static_cast<long>(scan_->ranges.size());
  if (full_circle_) {
    k %= n;
    return k < 0 ? k + n : k;
  }
  return k < 0 || k >= n ? kNoRay : k;
}

bool VisibleSpace::lidar_sees(const Eigen::Vector2d& p, double footprint, double margin) const {
  if (!rays_ok_) return false;
  const Scan& s = *scan_;
  const Eigen::Vector2d d = p - Eigen::Vector2d(robot_.x, robot_.y);
  const double dist = d.norm();
  if (!(dist < s.range_max)) return false;
  const std::optional<long> k0 = nearest_ray(d);
  if (!k0) return false;
  const auto n = static_cast<long>(s.ranges.size());
  const double half = dist > footprint ? std::asin(std::min(1.0, footprint / dist)) : std::numbers::pi;
  const double wd = half / std::fabs(s.angle_increment);
  const long w = std::isfinite(wd) && wd < static_cast<double>(n / 2) ? static_cast<long>(wd) : n / 2;
  for (long j = -w; j <= w; ++j) {
    const long k = ray_at(*k0 + j);
    if (k == kNoRay) continue;
    if (!s.is_return(static_cast<std::size_t>(k))) continue;
    double r = s.ranges[static_cast<std::size_t>(k)];
    r = std::min(r, s.range_max);
    if (r >= dist - margin) return true;
  }
  return false;
}

bool VisibleSpace::hidden_by(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double radius,
                             double margin) const {
  if (!rays_ok_) return false;
  const Scan& s = *scan_;
  const Eigen::Vector2d o(robot_.x, robot_.y);
  const Eigen::Vector2d d = p - o;
  const double dist = d.norm();
  if (!(dist < s.range_max)) return false;
  const std::optional<long> k0 = nearest_ray(d);
  const long k = k0 ? ray_at(*k0) : kNoRay;
  if (k == kNoRay) return false;
  if (!s.is_return(static_cast<std::size_t>(k))) return false;
  const double r = s.ranges[static_cast<std::size_t>(k)];
  if (!(r < dist - margin)) return false;
  const double bearing = s.angle_min + static_cast<double>(k) * s.angle_increment + robot_.yaw;
  const Eigen::Vector2d hit = o + r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  return (hit - q).norm() <= radius;
}

int VisibleSpace::person_near(const Eigen::Vector2d& p, double radius) const {
  return index_.nearest_within(p, radius);
}

void VisibleSpace::people_within(const Eigen::Vector2d& p, double radius, std::vector<int>& out) const {
  index_.within(p, radius, out);
}

bool explains_swerve(const Eigen::Vector2d& pos, const Eigen::Vector2d& heading, double turn,
                     const Eigen::Vector2d& cause, double range, double lateral) {
  const double hn = heading.norm();
  if (!(hn > 0.0)) return false;
  const Eigen::Vector2d h = heading / hn;
  const Eigen::Vector2d rel = cause - pos;
  if (rel.norm() > range) return false;
  const double ahead = rel.dot(h);
  if (ahead <= 0.0) return false;
  const double side = h.x() * rel.y() - h.y() * rel.x();  // > 0: cause on the person's left
  return std::fabs(side) <= lateral || side * turn < 0.0;
}

void RecentScans::retire_oldest() {
  spare_.push_back(std::move(kept_.front()));
  kept_.pop_front();
}

void RecentScans::forget_older(double now, double horizon, double tolerance) {
  while (!kept_.empty() && longer_than(now - kept_.front()->time, horizon, tolerance)) retire_oldest();
}

void RecentScans::add(double time, const Scan& scan, const Pose2& robot) {
  std::unique_ptr<Kept> k;
  if (spare_.empty()) {
    k = std::make_unique<Kept>();
  } else {
    k = std::move(spare_.back());
    spare_.pop_back();
  }
  k->time = time;
  k->scan = scan;  // reuses the ranges' storage
  k->visible.build(k->scan, robot, {});
  kept_.push_back(std::move(k));
}

bool RecentScans::any_sees(const Eigen::Vector2d& p, double footprint, double margin) const {
  for (const auto& k : kept_)
    if (k->visible.lidar_sees(p, footprint, margin)) return true;
  return false;
}

std::size_t RecentScans::sort_out(std::vector<Estimate>& estimates, std::vector<Estimate>& alone, double time,
                                  const Scan& scan, const Pose2& robot, bool scan_ok,
                                  const PredictorDef& def) {
  if (def.recently_seen == RecentlySeen::Fuse) return 0;
  forget_older(time, def.window_s, def.clock_tolerance_s);
  const std::size_t n = std::erase_if(estimates, [&](const Estimate& e) {
    if (!any_sees(e.mean, def.footprint_radius_m, def.explain_margin_m)) return false;
    if (def.recently_seen == RecentlySeen::Alone) alone.push_back(e);
    return true;
  });
  if (scan_ok) add(time, scan, robot);
  return n;
}

void RecentScans::clear() {
  while (!kept_.empty()) retire_oldest();
}

}  // namespace crowdsight::predictor
