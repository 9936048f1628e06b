#include <crowdsight/predictor/gaussian_shape.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace crowdsight::predictor {

bool make_reaction_input(const TrackWindow& window, int track_id, const PredictorDef& def,
                         ReactionInput& out) {
  const auto s = window.samples();
  if (s.size() < 2) return false;
  const TrackSample& cur = s[s.size() - 1];
  const TrackSample& prev = s[s.size() - 2];
  const WindowStats st = window.stats();
  out.track_id = track_id;
  out.now = cur.time;
  out.position = cur.position;
  out.prev_position = prev.position;
  out.velocity = cur.velocity;
  out.prev_velocity = prev.velocity;
  switch (def.velocity_source) {
    case VelocitySource::Current:
      out.direction = cur.velocity;
      break;
    case VelocitySource::Previous:
      out.direction = prev.velocity;
      break;
    case VelocitySource::WindowMean:
      out.direction = st.mean_velocity;
      break;
    case VelocitySource::WindowStart:
      out.direction = window_start(window, def.moving_window_start, def.min_speed_mps).velocity;
      break;
  }
  out.step_turn = cur.turn;
  out.turn = def.front_turn_source == TurnSource::Window ? st.net_turn : cur.turn;
  out.avg_speed = st.avg_speed;
  out.net_turn = st.net_turn;
  out.path_length = st.path_length;
  return true;
}

double reaction_range(const ReactionInput& in, const PredictorDef& def) {
  if (def.reaction_time_s > 0.0) return in.avg_speed * def.reaction_time_s;
  return def.max_reaction_range_m > 0.0 ? def.max_reaction_range_m : std::numeric_limits<double>::infinity();
}

double front_relative_position(double obstacle_clearance, double turn, double eps) {
  return std::fabs(obstacle_clearance / (std::tan(turn) + eps));
}

double side_radius(double d_s, double turn, double eps) {
  return d_s / (turn + eps);
}

namespace {

bool finite_estimate(const Estimate& e) {
  return e.mean.allFinite() && e.cov.allFinite() && std::isfinite(e.timestamp);
}

}  // namespace

void noisy_estimates(const ReactionInput& in, const PredictorDef& def, std::vector<Estimate>& out) {
  const double eps = def.epsilon;
  const double m = gradient_m(in.prev_velocity, in.velocity);
  const Eigen::Matrix2d c = base_covariance(shape_thresh(in.avg_speed, def.shape_floor_m2));
  // Ours: a gentle turn puts the implied obstacle (front distance, side radius) far from the person; beyond
  // the range at which people react to anything it was no reaction (goal seeking, tracking jitter).
  const double range = reaction_range(in, def);
  const auto in_range = [range](double d) { return d <= range; };
  // v2 orientation (the paper's prose): side patches elongate along the moving direction, front patches
  // across it (the base C's major axis is at +45 deg, so rotate by heading -/+ pi/4).
  const bool motion = def.shape_orientation == ShapeOrientation::Motion;
  const double heading = std::atan2(in.velocity.y(), in.velocity.x());
  if (def.enable_front && in_range(front_relative_position(def.obstacle_clearance_m, in.turn, eps))) {
    // Paper: alpha = atan(vy / (vx + eps)). Our reading: atan2(vy, vx), the quadrant-correct heading (the
    // one-argument form would put the estimate behind every person walking towards -x).
    const double alpha = std::atan2(in.direction.y(), in.direction.x());
    const double rel = front_relative_position(def.obstacle_clearance_m, in.turn, eps);
    Estimate e;
    e.kind = EstimateKind::Front;
    e.mean = in.position + rel * Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
    e.cov = rotate_covariance(
        c, motion ? heading + std::numbers::pi / 4.0 : rotation_angle(EstimateKind::Front, m, in.step_turn));
    e.timestamp = in.now + rel / in.avg_speed;
    e.created = in.now;
    e.source_track = in.track_id;
    if (finite_estimate(e)) out.push_back(e);
  }
  // A side estimate and its mirror across the path, `radius` along the unit normal `u`.
  // sign +1 with the signed window radius (v2) is the centre of curvature (the side turned toward), -1 its
  // mirror (the side turned away from); the paper's one-step pair has no such order and keeps both.
  auto side_pair = [&](double radius, const Eigen::Vector2d& u, const Eigen::Matrix2d& cov,
                       SideEstimates which = SideEstimates::Both) {
    for (double sign : {1.0, -1.0}) {
      if ((which == SideEstimates::TurnedAway && sign > 0) ||
          (which == SideEstimates::TurnCentre && sign < 0))
        continue;
      Estimate e;
      e.kind = EstimateKind::Side;
      e.mean = in.position + sign * radius * u;
      e.cov = cov;
      e.timestamp = in.now;
      e.created = in.now;
      e.source_track = in.track_id;
      if (finite_estimate(e)) out.push_back(e);
    }
  };
  if (def.enable_side && def.side_over_window) {
    // v2: the dynamic window's radius of curvature, path length / net turn, centred perpendicular to the
    // current velocity on the turn's side, and its mirror.
    const double radius = side_radius(in.path_length, in.net_turn, eps);
    const double vn = in.velocity.norm();
    if (in_range(std::fabs(radius)) && vn > 0.0) {
      const Eigen::Vector2d u(-in.velocity.y() / vn, in.velocity.x() / vn);
      const Eigen::Matrix2d cov = rotate_covariance(
          c, motion ? heading - std::numbers::pi / 4.0 : rotation_angle(EstimateKind::Side, m, in.step_turn));
      side_pair(radius, u, cov, def.side_estimates);
    }
  } else if (def.enable_side &&
             in_range(std::fabs(side_radius((in.position - in.prev_position).norm(), in.step_turn, eps)))) {
    // Paper, as written: beta = atan(-vx / (vy + eps)) is perpendicular to the velocity (up to sign, which
    // the mirrored pair makes irrelevant); radius = d_S / (turning_angle + eps).
    const double d_s = (in.position - in.prev_position).norm();
    const double radius = side_radius(d_s, in.step_turn, eps);
    const double beta = std::atan(-in.direction.x() / (in.direction.y() + eps));
    const Eigen::Vector2d u(std::cos(beta), std::sin(beta));
    const Eigen::Matrix2d cov = rotate_covariance(
        c, motion ? heading - std::numbers::pi / 4.0 : rotation_angle(EstimateKind::Side, m, in.step_turn));
    side_pair(radius, u, cov);
  }
}

}  // namespace crowdsight::predictor
