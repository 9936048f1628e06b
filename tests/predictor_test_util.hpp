// Shared helpers for the predictor tests: synthetic walkers and scans (no simulator).
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

namespace crowdsight::predictor::testutil {

/// A full-circle scan of `rays` rays, every ray at `range`. Rays sit half an increment off 0 so that no
/// ray lies on a sector boundary.
inline Scan uniform_scan(int rays, double range, double range_max = 3.0) {
  Scan s;
  s.angle_increment = 2.0 * std::numbers::pi / rays;
  s.angle_min = 0.5 * s.angle_increment;
  s.range_max = range_max;
  s.ranges.assign(static_cast<std::size_t>(rays), static_cast<float>(range));
  return s;
}

/// Sets the rays whose bearing (robot frame) lies in [from, to] (rad) to `range`.
inline void set_rays(Scan& s, double from, double to, double range) {
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const double b = s.angle_min + static_cast<double>(i) * s.angle_increment;
    if (b >= from && b <= to) s.ranges[i] = static_cast<float>(range);
  }
}

/// One frame of a synthetic walker.
struct WalkerFrame {
  double time;
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

/// A walker heading towards +x at `speed`, swerving around a point obstacle at `obstacle` with a simple
/// exponential repulsion (social-force-like): dv/dt = (v_des - v)/tau + A exp(-(d - R)/B) n, with the
/// speed held at `speed` (people keep their pace and steer). Integrated at 1 ms, sampled every `frame_dt`.
inline std::vector<WalkerFrame> swerving_walker(Eigen::Vector2d start, Eigen::Vector2d obstacle, double speed,
                                                double duration, double frame_dt = 0.1) {
  std::vector<WalkerFrame> out;
  Eigen::Vector2d p = start, v(speed, 0.0);
  const double h = 0.001, tau = 0.5, a = 4.0, b = 0.2, r = 0.5;
  const int sub = static_cast<int>(std::lround(frame_dt / h));
  const int frames = static_cast<int>(std::lround(duration / frame_dt));
  for (int f = 0; f <= frames; ++f) {
    out.push_back({f * frame_dt, p, v});
    for (int k = 0; k < sub; ++k) {
      const Eigen::Vector2d d = p - obstacle;
      const double dist = d.norm();
      const Eigen::Vector2d force = a * std::exp(-(dist - r) / b) * d / dist;
      const Eigen::Vector2d v_des(speed, 0.0);
      v += h * ((v_des - v) / tau + force);
      v = speed * v.normalized();
      p += h * v;
    }
  }
  return out;
}

}  // namespace crowdsight::predictor::testutil
