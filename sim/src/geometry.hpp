// Private planar geometry helpers shared by the world, the walkers and the LiDAR.
#pragma once

#include <crowdsight/sim/world.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crowdsight::sim::detail {

/// World-frame outline of a box or polygon obstacle, counter-clockwise. Empty for circles.
inline std::vector<Vec2> outline_of(const ObstacleDef& o) {
  std::vector<Vec2> v;
  if (o.type == ShapeType::Box) {
    const double c = std::cos(o.angle), s = std::sin(o.angle);
    const Vec2 ax{c, s}, ay{-s, c};
    const double hx = o.half_extents.x(), hy = o.half_extents.y();
    v = {o.center - hx * ax - hy * ay, o.center + hx * ax - hy * ay, o.center + hx * ax + hy * ay,
         o.center - hx * ax + hy * ay};
  } else if (o.type == ShapeType::Polygon) {
    v = o.vertices;
  }
  return v;
}

/// Centre and radius of a circle enclosing the obstacle.
inline void bounding_circle(const ObstacleDef& o, const std::vector<Vec2>& outline, Vec2& c, double& r) {
  if (o.type == ShapeType::Circle) {
    c = o.center;
    r = o.radius;
    return;
  }
  c = Vec2::Zero();
  for (const auto& p : outline) c += p;
  c /= static_cast<double>(std::max<std::size_t>(outline.size(), 1));
  r = 0.0;
  for (const auto& p : outline) r = std::max(r, (p - c).norm());
}

/// Distance from p to the obstacle's surface (negative inside) and the nearest surface point.
inline double surface_distance(const ObstacleDef& o, const std::vector<Vec2>& outline, const Vec2& p,
                               Vec2* nearest = nullptr) {
  if (o.type == ShapeType::Circle) {
    const Vec2 d = p - o.center;
    const double n = d.norm();
    if (nearest)
      *nearest = n > 1e-12 ? Vec2(o.center + d * (o.radius / n)) : Vec2(o.center + Vec2(o.radius, 0));
    return n - o.radius;
  }
  if (nearest) *nearest = o.center;
  double best = 1e300;
  bool inside = true;
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[(i + 1) % n];
    const Vec2 e = b - a;
    const double t = std::clamp((p - a).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
    const Vec2 q = a + t * e;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best) {
      best = d2;
      if (nearest) *nearest = q;
    }
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
  }
  best = std::sqrt(best);
  return inside ? -best : best;
}

/// Wrap an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace crowdsight::sim::detail
