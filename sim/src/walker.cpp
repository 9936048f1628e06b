#include "walker.hpp"

#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace crowdsight::sim::detail {

WalkerModel::WalkerModel(const WalkerDef& d, double step)
    : def(d),
      dt(step),
      cos_half_fov(std::cos(0.5 * d.reaction_fov)),
      sin_half_fov(std::sin(0.5 * d.reaction_fov)),
      cos_turn(std::cos(std::min(d.turn_rate_max * step, 3.14159265358979323846))),
      sin_turn(std::sin(std::min(d.turn_rate_max * step, 3.14159265358979323846))) {}

WalkerOutput walker_step(const WalkerModel& model, const Vec2& position, double radius, const Vec2& goal,
                         double preferred_speed, const std::vector<Percept>& percepts, WalkerState& state) {
  const WalkerDef& def = model.def;
  WalkerOutput out;
  const Vec2 h = state.heading;
  const Vec2 left{-h.y(), h.x()};
  const double cos_half_fov = model.cos_half_fov;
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
    const double x = 1.0 - d / R;
    const double w = kRepulsionExponent == 1.0 ? x : std::pow(x, kRepulsionExponent);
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
  double n = dir.norm();
  dir = n > 1e-9 ? Vec2(dir / n) : h;
  for (const Percept& p : percepts) {
    const Vec2 to = p.surface - position;
    const double d = to.norm();
    if (d - radius >= kContactMargin || d < 1e-9) continue;
    const Vec2 u = to / d;
    const double into = dir.dot(u);
    if (into > 0) dir -= into * u;
  }
  n = dir.norm();
  dir = n > 1e-6 ? Vec2(dir / n) : h;

  // Turn towards dir by at most turn_rate_max * dt (rotations by dot/cross, no angles).
  const double cm = model.cos_turn, sm = model.sin_turn;
  const double c = std::clamp(h.dot(dir), -1.0, 1.0);
  const double sn = h.x() * dir.y() - h.y() * dir.x();
  double c_left;  // cosine of the turn still needed after this step
  if (c >= cm) {
    state.heading = dir;
    c_left = 1.0;
  } else {
    const double sgn = sn >= 0 ? 1.0 : -1.0;
    state.heading = Vec2(cm * h.x() - sgn * sm * h.y(), sgn * sm * h.x() + cm * h.y()).normalized();
    c_left = c * cm + std::fabs(sn) * sm;  // cos(angle - max_turn)
  }
  const double fraction = std::max(kMinTurnSpeedFraction, c_left);
  const double target = preferred_speed * fraction;
  const double max_dv = def.accel_max * model.dt;
  state.speed += std::clamp(target - state.speed, -max_dv, max_dv);
  if (state.speed < 0) state.speed = 0;
  return out;
}

}  // namespace crowdsight::sim::detail
