#include <crowdsight/eval/shadow.hpp>

#include <cmath>
#include <numbers>

namespace crowdsight::eval {

int ray_through(const predictor::Pose2& robot, const predictor::Scan& s, const Eigen::Vector2d& p) {
  const auto n = static_cast<long>(s.ranges.size());
  if (n == 0 || !(std::abs(s.angle_increment) > 0.0)) return -1;
  const double inc = std::abs(s.angle_increment);
  // Bearing relative to ray 0 in units of rays, wrapped into [-0.5, rays per turn - 0.5).
  double rel = std::atan2(p.y() - robot.y, p.x() - robot.x) - robot.yaw - s.angle_min;
  if (s.angle_increment < 0) rel = -rel;
  const double turn = 2.0 * std::numbers::pi / inc;
  double b = rel / inc;
  b -= std::floor((b + 0.5) / turn) * turn;
  long k = std::lround(b);
  if (static_cast<double>(n) >= turn - 1e-6) k %= n;  // a full circle: the last ray neighbours ray 0
  if (k < 0 || k >= n) return -1;
  return static_cast<int>(k);
}

bool point_hidden(const predictor::Pose2& robot, const predictor::Scan& s, const Eigen::Vector2d& p) {
  const double d = std::hypot(p.x() - robot.x, p.y() - robot.y);
  if (!(d <= s.range_max)) return true;
  if (d == 0.0) return false;
  const int k = ray_through(robot, s, p);
  if (k < 0) return true;
  const double r = s.ranges[static_cast<std::size_t>(k)];
  if (!std::isfinite(r)) return true;
  if (r >= s.range_max) return false;
  return d > r;
}

}  // namespace crowdsight::eval
