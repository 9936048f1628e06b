#include "social_force.hpp"

#include <algorithm>
#include <cmath>

namespace crowdsight::sim::detail {

Vec2 social_force_step(const SocialForceDef& def, const AgentInput& me, const std::vector<Neighbor>& people,
                       const std::vector<ObstaclePoint>& obstacles) {
  const Vec2& x = me.position;
  const Vec2& v = me.velocity;
  Vec2 to = me.target - x;
  const double dist = to.norm();
  const Vec2 e = dist > 1e-9 ? Vec2(to / dist) : Vec2::Zero();
  Vec2 a = (me.preferred_speed * e - v) / def.tau;
  const double vn = v.norm();
  const Vec2 motion = vn > 1e-6 ? Vec2(v / vn) : (dist > 1e-9 ? e : me.heading);
  const double inv_b = 1.0 / def.b_people, inv_bw = 1.0 / def.b_obstacle;
  for (const Neighbor& p : people) {
    const Vec2 d = x - p.position;
    const double dij = d.norm();
    if (dij < 1e-9) continue;
    const Vec2 n = d / dij;
    const double rij = me.radius + p.radius;
    if (dij - rij > def.range) continue;
    const double cos_phi = -n.dot(motion);
    const double w = def.lambda + (1.0 - def.lambda) * 0.5 * (1.0 + cos_phi);
    double f = def.a_people * std::exp((rij - dij) * inv_b) * w;
    const double overlap = rij - dij;
    if (overlap > 0) {
      f += def.body_k * overlap;
      const Vec2 t(-n.y(), n.x());
      a += def.friction_kappa * overlap * (p.velocity - v).dot(t) * t;
    }
    a += f * n;
  }
  for (const ObstaclePoint& o : obstacles) {
    const Vec2 d = x - o.surface;
    const double diw = d.norm();
    if (diw < 1e-9 || diw - me.radius > def.range) continue;
    const Vec2 n = d / diw;
    double f = def.a_obstacle * std::exp((me.radius - diw) * inv_bw);
    const double overlap = me.radius - diw;
    if (overlap > 0) {
      f += def.body_k * overlap;
      const Vec2 t(-n.y(), n.x());
      a -= def.friction_kappa * overlap * v.dot(t) * t;
    }
    a += f * n;
  }
  Vec2 out = v + me.dt * a;
  const double vmax = def.max_speed_factor * me.preferred_speed;
  const double s = out.norm();
  if (s > vmax) out *= vmax / s;
  return out;
}

}  // namespace crowdsight::sim::detail
