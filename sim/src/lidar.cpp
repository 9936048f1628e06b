// Analytic LiDAR: gather the shapes within range once, then for each shape intersect only the rays
// inside the angular interval it subtends from the robot (ray-circle, ray-segment).
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/world.hpp>

#include "geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowdsight::sim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct RayFan {
  int rays = 0;
  double yaw0 = 0.0;  // world angle of ray 0
  double inc = 0.0;
  bool full = false;  // 360 deg: ray indices wrap
  std::vector<double> cx, cy;
};

/// Calls f(i) for every ray whose world angle lies in [a0, a0 + width] (width <= pi).
template <class F>
void for_rays_in(const RayFan& fan, double a0, double width, F&& f) {
  double rel = std::fmod(a0 - fan.yaw0, kTwoPi);
  if (rel < 0) rel += kTwoPi;
  auto run = [&](double lo) {
    long k0 = static_cast<long>(std::ceil(lo / fan.inc - 1e-9));
    long k1 = static_cast<long>(std::floor((lo + width) / fan.inc + 1e-9));
    if (fan.full) {
      for (long k = k0; k <= k1; ++k) f(static_cast<int>(((k % fan.rays) + fan.rays) % fan.rays));
      return;
    }
    k0 = std::max(k0, 0L);
    k1 = std::min(k1, static_cast<long>(fan.rays) - 1);
    for (long k = k0; k <= k1; ++k) f(static_cast<int>(k));
  };
  if (fan.full) {
    run(rel);
  } else {
    run(rel);
    run(rel - kTwoPi);
  }
}

}  // namespace

void cast_scan(const World& world, const LidarDef& def, Rng& noise, LidarScan& out) {
  const Pose2 pose = world.robot_pose();
  const int rays = std::max(def.rays, 1);
  const double range_max = def.range_max;
  RayFan fan;
  fan.rays = rays;
  fan.full = def.fov >= kTwoPi - 1e-9;
  out.scan.angle_min = fan.full ? -std::numbers::pi : -0.5 * def.fov;
  out.scan.angle_increment = fan.full ? kTwoPi / rays : (rays > 1 ? def.fov / (rays - 1) : 0.0);
  out.scan.range_max = range_max;
  fan.yaw0 = pose.yaw + out.scan.angle_min;
  fan.inc = out.scan.angle_increment > 0 ? out.scan.angle_increment : 1.0;

  // Ray directions by complex rotation, re-anchored every 64 rays (exact enough, no per-ray sincos).
  thread_local std::vector<double> cx, cy, best;
  cx.resize(static_cast<std::size_t>(rays));
  cy.resize(static_cast<std::size_t>(rays));
  best.assign(static_cast<std::size_t>(rays), range_max);
  {
    const double ci = std::cos(out.scan.angle_increment), si = std::sin(out.scan.angle_increment);
    double x = 0, y = 0;
    for (int i = 0; i < rays; ++i) {
      if (i % 64 == 0) {
        const double a = fan.yaw0 + i * out.scan.angle_increment;
        x = std::cos(a), y = std::sin(a);
      }
      cx[static_cast<std::size_t>(i)] = x;
      cy[static_cast<std::size_t>(i)] = y;
      const double nx = x * ci - y * si;
      y = x * si + y * ci;
      x = nx;
    }
  }
  out.hits.assign(static_cast<std::size_t>(rays), RayHit{});
  const double ox = pose.x, oy = pose.y;

  auto circle = [&](double px, double py, double r, HitKind kind, int id) {
    const double dx = px - ox, dy = py - oy;
    const double d2 = dx * dx + dy * dy;
    const double d = std::sqrt(d2);
    if (d - r >= range_max) return;
    if (d <= r) {  // the robot is inside: every ray is blocked at 0
      for (int i = 0; i < rays; ++i) {
        best[static_cast<std::size_t>(i)] = 0.0;
        out.hits[static_cast<std::size_t>(i)] = {kind, id};
      }
      return;
    }
    const double half = std::asin(r / d);
    const double c2 = d2 - r * r;
    for_rays_in(fan, std::atan2(dy, dx) - half, 2.0 * half, [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      const double b = cx[k] * dx + cy[k] * dy;
      const double disc = b * b - c2;
      if (disc < 0) return;
      const double t = b - std::sqrt(disc);
      if (t >= 0 && t < best[k]) {
        best[k] = t;
        out.hits[k] = {kind, id};
      }
    });
  };

  auto polygon = [&](const std::vector<Vec2>& v, int id) {
    const std::size_t n = v.size();
    for (std::size_t e = 0; e < n; ++e) {
      const Vec2& a = v[e];
      const Vec2& b = v[(e + 1) % n];
      const double ex = b.x() - a.x(), ey = b.y() - a.y();
      const double ax = a.x() - ox, ay = a.y() - oy;
      // Counter-clockwise outline: the edge faces the robot iff the robot is on its right side.
      if (ex * ay - ey * ax <= 0) continue;
      const double bx = b.x() - ox, by = b.y() - oy;
      // Seen from the robot, a facing edge of a counter-clockwise outline runs clockwise: b -> a.
      const double a0 = std::atan2(by, bx);
      double width = std::atan2(ay, ax) - a0;
      if (width < 0) width += kTwoPi;
      if (width > std::numbers::pi) continue;
      for_rays_in(fan, a0, width, [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        // Solve o + t u = a + s e:  t = (a x e) / (u x e)
        const double den = cx[k] * ey - cy[k] * ex;
        if (std::fabs(den) < 1e-15) return;
        const double t = (ax * ey - ay * ex) / den;
        if (t >= 0 && t < best[k]) {
          best[k] = t;
          out.hits[k] = {HitKind::Obstacle, id};
        }
      });
    }
  };

  for (const Obstacle& o : world.obstacles()) {
    const double dx = o.bound_center.x() - ox, dy = o.bound_center.y() - oy;
    const double reach = range_max + o.bound_radius;
    if (dx * dx + dy * dy > reach * reach) continue;
    if (o.shape.type == ShapeType::Circle)
      circle(o.shape.center.x(), o.shape.center.y(), o.shape.radius, HitKind::Obstacle, o.id);
    else
      polygon(o.outline, o.id);
  }
  for (const PersonState& p : world.people())
    circle(p.position.x(), p.position.y(), p.radius, HitKind::Person, p.id);

  out.scan.ranges.resize(static_cast<std::size_t>(rays));
  for (int i = 0; i < rays; ++i) {
    const auto k = static_cast<std::size_t>(i);
    double r = best[k];
    if (def.noise_sigma > 0 && out.hits[k].kind != HitKind::None)
      r = std::clamp(r + noise.normal(0.0, def.noise_sigma), 0.0, range_max);
    out.scan.ranges[k] = static_cast<float>(r);
  }
}

}  // namespace crowdsight::sim
