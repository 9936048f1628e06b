#include <crowdsight/predictor/sector_clearing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowdsight::predictor {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

ScanStatus check_scan(const Scan& scan, int expected_rays) {
  if (scan.ranges.empty()) return ScanStatus::Empty;
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) || scan.angle_increment == 0.0 ||
      !std::isfinite(scan.range_max) || scan.range_max <= 0.0 ||
      std::fabs(scan.angle_increment) * static_cast<double>(scan.ranges.size()) > kTwoPi + 1e-6)
    return ScanStatus::BadGeometry;
  if (expected_rays > 0 && scan.ranges.size() != static_cast<std::size_t>(expected_rays))
    return ScanStatus::WrongSize;
  return ScanStatus::Ok;
}

int sector_of(double bearing, int sectors) {
  double b = std::fmod(bearing, kTwoPi);
  if (b < 0.0) b += kTwoPi;
  const int i = static_cast<int>(b / (kTwoPi / sectors));
  return std::clamp(i, 0, sectors - 1);
}

void compute_sector_thresholds(const Scan& scan, int sectors, SectorThresholds& out) {
  const auto n = static_cast<std::size_t>(sectors);
  out.range_max = scan.range_max;
  out.ray.assign(n, 0.0);
  out.threshold.assign(n, 0.0);
  out.ray_count.assign(n, 0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.is_return(i)) continue;
    double r = scan.ranges[i];
    r = std::min(r, scan.range_max);
    const auto s = static_cast<std::size_t>(
        sector_of(scan.angle_min + static_cast<double>(i) * scan.angle_increment, sectors));
    out.ray[s] += r;
    ++out.ray_count[s];
  }
  for (std::size_t s = 0; s < n; ++s)
    if (out.ray_count[s] > 0) out.ray[s] /= out.ray_count[s];
  for (std::size_t s = 0; s < n; ++s) {
    const double left = out.ray[(s + n - 1) % n];
    const double right = out.ray[(s + 1) % n];
    out.threshold[s] = (left + out.ray[s] + right) / 3.0;
  }
}

bool clearing_keeps(const SectorThresholds& st, const Pose2& robot, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - Eigen::Vector2d(robot.x, robot.y);
  const double dist = d.norm();
  const double bearing = std::atan2(d.y(), d.x()) - robot.yaw;
  const auto s = static_cast<std::size_t>(sector_of(bearing, static_cast<int>(st.threshold.size())));
  return dist >= st.threshold[s] && dist < st.range_max;
}

}  // namespace crowdsight::predictor
