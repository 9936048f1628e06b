#include "walker.hpp"

#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace crowdsight::sim::detail {

WalkerOutput walker_step(const WalkerDef& def, double dt, const Vec2& position, const Vec2& goal,
                         double preferred_speed, const std::vector<Percept>& percepts, WalkerState& state) {
  WalkerOutput out;
  const Vec2 h{std::cos(state.heading), std::sin(state.heading)};
  const Vec2 left{-h.y(), h.x()};
  const double cos_half_fov = std::cos(0.5 * def.reaction_fov);
  const double R = def.reaction_distance;

  Vec2 goal_dir = goal - position;
  const double goal_dist = goal_dir.norm();
  goal_dir = goal_dist > 1e-9 ? Vec2(goal_dir / goal_dist) : h;

  Vec2 rep = Vec2::Zero();
  double best_w = 0.0;
  for (const Percept& p : percepts) {
    const Vec2 to = p.surface - position;
    const double d = to.norm();
    if (d >= R || d < 1e-9) continue;
    const Vec2 u = to / d;  // towards the surface
    if (u.dot(h) < cos_half_fov) continue;
    const double w = std::pow(1.0 - d / R, kRepulsionExponent);
    const double ahead = u.dot(h);  // a_k (n = -u)
    const double cross = h.x() * u.y() - h.y() * u.x();
    int side;
    if (std::fabs(cross) < 0.05)
      side = state.side != 0 ? state.side : -1;  // straight ahead: keep the last side, else go right
    else
      side = cross > 0 ? -1 : 1;  // it is on the left: swerve right
    if (ahead > 0.7) state.side = side;
    rep += w * (-u + std::max(0.0, ahead) * static_cast<double>(side) * left);
    if (w > best_w) {
      best_w = w;
      out.reacting_to_obstacle = p.obstacle;
      out.reacting_to_person = p.person;
    }
  }
  out.reacting = best_w > 0.0;
  if (!out.reacting) state.side = 0;

  Vec2 dir = goal_dir + def.repulsion_gain * rep;
  const double n = dir.norm();
  dir = n > 1e-9 ? Vec2(dir / n) : h;

  const double want = wrap_angle(std::atan2(dir.y(), dir.x()) - state.heading);
  const double max_turn = def.turn_rate_max * dt;
  state.heading = wrap_angle(state.heading + std::clamp(want, -max_turn, max_turn));

  const double turn_left = std::fabs(want) - std::min(std::fabs(want), max_turn);
  const double fraction = std::max(kMinTurnSpeedFraction, std::cos(std::min(turn_left, 1.5)));
  const double target = preferred_speed * fraction;
  const double max_dv = def.accel_max * dt;
  state.speed += std::clamp(target - state.speed, -max_dv, max_dv);
  if (state.speed < 0) state.speed = 0;
  return out;
}

}  // namespace crowdsight::sim::detail
