#include <crowdsight/predictor/gaussian_shape.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace crowdsight::predictor {

double shape_thresh(double avg_speed, double floor) {
  const double t = avg_speed < 0.2 ? 1.5 * avg_speed : 0.3;
  return std::max(t, floor);
}

Eigen::Matrix2d base_covariance(double thresh) {
  Eigen::Matrix2d c;
  c << thresh, thresh / 2.0, thresh / 2.0, thresh;
  return c;
}

double gradient_m(const Eigen::Vector2d& v_prev, const Eigen::Vector2d& v_cur) {
  const double dx = v_cur.x() - v_prev.x();
  if (dx == 0.0) return std::numeric_limits<double>::infinity();
  return (v_cur.y() - v_prev.y()) / dx;
}

double rotation_angle(EstimateKind kind, double m, double turn) {
  const double base = std::atan(m);  // atan(+-inf) = +-pi/2
  return kind == EstimateKind::Front ? base + std::numbers::pi / 4.0 - turn : base - std::numbers::pi / 4.0;
}

Eigen::Matrix2d rotate_covariance(const Eigen::Matrix2d& c, double theta) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(theta).toRotationMatrix();
  const Eigen::Matrix2d out = r * c * r.transpose();
  return 0.5 * (out + out.transpose());
}

}  // namespace crowdsight::predictor
