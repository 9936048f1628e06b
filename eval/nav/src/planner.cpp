#include <crowdsight/nav/planner.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace crowdsight::nav {

namespace {
double wrap(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}
}  // namespace

std::uint8_t layer_cost(const predictor::Costmap& map, const Vec2& p) {
  const auto& d = map.def;
  const int c = static_cast<int>(std::floor((p.x() - d.origin_x) / d.resolution));
  const int r = static_cast<int>(std::floor((p.y() - d.origin_y) / d.resolution));
  if (c < 0 || r < 0 || c >= d.width || r >= d.height) return 0;
  return map.at(c, r);
}

std::uint8_t footprint_cost(const predictor::Costmap& map, const Vec2& p, double radius) {
  // The centre and 8 points on the footprint's rim (every 45 deg).
  constexpr double k = 0.70710678118654752;
  static const Vec2 dirs[8] = {{1, 0}, {k, k}, {0, 1}, {-k, k}, {-1, 0}, {-k, -k}, {0, -1}, {k, -k}};
  std::uint8_t best = layer_cost(map, p);
  for (const Vec2& u : dirs) {
    const std::uint8_t c = layer_cost(map, p + radius * u);
    if (c != predictor::kCostUnknown) best = std::max(best, c);
  }
  return best;
}

Planner::Planner(const PlannerDef& def) : def_(def) {}

Command Planner::plan(const PlannerInput& in) {
  const PlannerDef& d = def_;
  rollouts_.clear();
  const Vec2 pos(in.pose.x, in.pose.y);
  Command cmd;
  if ((in.goal - pos).norm() <= d.goal_tolerance) return cmd;
  // Distance to go: along the route when there is one, else straight.
  auto to_go = [&](const Vec2& p) { return in.route ? in.route->distance(p) : (in.goal - p).norm(); };
  const double goal_dist = to_go(pos);

  const int steps = std::max(1, static_cast<int>(std::lround(d.horizon_s / d.step_s)));
  const double reach = d.v_max * d.horizon_s + d.robot_radius + d.clearance_scale;
  grid_.build(pos, reach, d.grid_resolution, in.returns, std::max(d.clearance_scale, 0.5) + d.robot_radius,
              d.robot_radius + d.safety_margin + 0.05);

  const double T = d.control_period;
  const double v_lo = std::max(0.0, in.v - d.accel_max * T), v_hi = std::min(d.v_max, in.v + d.accel_max * T);
  const double w_lo = std::max(-d.omega_max, in.omega - d.alpha_max * T);
  const double w_hi = std::min(d.omega_max, in.omega + d.alpha_max * T);
  const int nv = std::max(2, d.v_samples), nw = std::max(2, d.omega_samples);
  // Already closer than the margins (squeezed in a doorway, a person walked up): only getting closer still
  // counts as a collision, so the robot can always back out of it.
  const double inf = std::numeric_limits<double>::infinity();
  double gap_now = inf;
  for (const auto& tr : in.people)
    gap_now = std::min(gap_now, (tr.position - pos).norm() - d.robot_radius - d.person_radius);
  const double clear_limit = std::min(d.safety_margin, grid_.near_distance(pos) - d.robot_radius - 1e-3);
  const double people_limit = std::min(d.safety_margin, gap_now - 1e-3);

  rollouts_.reserve(static_cast<std::size_t>(nv * nw));
  for (int iv = 0; iv < nv; ++iv) {
    const double v = v_lo + (v_hi - v_lo) * iv / (nv - 1);
    for (int iw = 0; iw < nw; ++iw) {
      const double w = w_lo + (w_hi - w_lo) * iw / (nw - 1);
      Rollout ro;
      ro.v = v, ro.omega = w;
      ro.poses.reserve(static_cast<std::size_t>(steps));
      ro.min_clearance = inf, ro.min_people_gap = inf, ro.collision_time = inf;
      predictor::Pose2 p = in.pose;
      double clear_pen = 0, people_pen = 0, map_pen = 0;
      double lethal_t = -1.0;  // time of the first step on a lethal/inscribed cell (-1: none)
      int used = 0;
      for (int k = 1; k <= steps; ++k) {
        const double mid = p.yaw + 0.5 * w * d.step_s;
        p.x += v * std::cos(mid) * d.step_s;
        p.y += v * std::sin(mid) * d.step_s;
        p.yaw = wrap(p.yaw + w * d.step_s);
        ro.poses.push_back(p);
        ++used;
        const double t = k * d.step_s;
        const Vec2 q(p.x, p.y);
        const double clearance = grid_.distance(q) - d.robot_radius;
        ro.min_clearance = std::min(ro.min_clearance, clearance);
        clear_pen += std::max(0.0, 1.0 - clearance / d.clearance_scale);
        double gap = inf;
        for (const auto& tr : in.people) {
          const Vec2 e = tr.position + t * tr.velocity;
          gap = std::min(gap, (e - q).norm() - d.robot_radius - d.person_radius);
        }
        ro.min_people_gap = std::min(ro.min_people_gap, gap);
        if (gap < inf) people_pen += std::max(0.0, 1.0 - gap / d.people_scale);
        if (in.layer) {
          const std::uint8_t c = footprint_cost(*in.layer, q, d.robot_radius);
          if (c >= predictor::kCostInscribed && c != predictor::kCostUnknown && lethal_t < 0) lethal_t = t;
          map_pen += c == predictor::kCostUnknown ? 0.0 : std::min<double>(c, 252) / 252.0;
        }
        const bool hit = (clearance < clear_limit && grid_.near_distance(q) - d.robot_radius < clear_limit) ||
                         gap < people_limit;
        if (hit) {
          ro.collision_time = t;
          break;  // score the rollout up to its collision
        }
      }
      ro.admissible = ro.collision_time > v / d.accel_max + d.brake_time_s;
      const predictor::Pose2& e = ro.poses.back();
      const Vec2 end(e.x, e.y);
      Vec2 to_goal = in.goal - end;  // direction to go: down the route's gradient, else straight
      if (in.route) {
        const double h = 0.1;
        to_goal = -Vec2(to_go(end + Vec2(h, 0)) - to_go(end - Vec2(h, 0)),
                        to_go(end + Vec2(0, h)) - to_go(end - Vec2(0, h)));
      }
      const double heading_err =
          to_goal.norm() > 1e-9 ? std::fabs(wrap(std::atan2(to_goal.y(), to_goal.x()) - e.yaw)) : 0.0;
      const double end_dist = to_go(end);
      const double n = static_cast<double>(used);
      ro.score = d.w_progress * (goal_dist - end_dist) / std::max(1e-9, d.v_max * d.horizon_s) -
                 d.w_heading * heading_err / std::numbers::pi - d.w_clearance * clear_pen / n -
                 d.w_people * people_pen / n - d.w_costmap * map_pen / n -
                 (lethal_t >= 0 ? d.w_lethal * (1.0 - lethal_t / (d.horizon_s + d.step_s)) : 0.0) +
                 d.w_speed * v / std::max(1e-9, d.v_max);
      if (ro.collision_time < inf) ro.score -= d.w_collision * (1.0 - ro.collision_time / d.horizon_s);
      rollouts_.push_back(std::move(ro));
    }
  }
  int best = -1;
  for (int i = 0; i < static_cast<int>(rollouts_.size()); ++i) {
    const Rollout& r = rollouts_[static_cast<std::size_t>(i)];
    if (!r.admissible) continue;
    if (best < 0 || r.score > rollouts_[static_cast<std::size_t>(best)].score) best = i;
  }
  if (best >= 0) {
    cmd.v = rollouts_[static_cast<std::size_t>(best)].v;
    cmd.omega = rollouts_[static_cast<std::size_t>(best)].omega;
    cmd.chosen = best;
    return cmd;
  }
  // Nothing admissible: brake as hard as possible, turn the way that collides latest.
  const Rollout* pick = nullptr;
  for (const Rollout& r : rollouts_)
    if (!pick || r.collision_time > pick->collision_time ||
        (r.collision_time == pick->collision_time && r.score > pick->score))
      pick = &r;
  if (pick) cmd.omega = pick->omega;
  cmd.v = 0.0;
  return cmd;
}

}  // namespace crowdsight::nav
