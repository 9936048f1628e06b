// Shared helpers of the eval tests.
#pragma once

#include <crowdsight/sim/world.hpp>

#include <numbers>
#include <utility>
#include <vector>

namespace crowdsight::eval::test {

/// A circular static obstacle as World makes them: shape, enclosing circle (the evaluator's box for it).
inline sim::Obstacle circle(int id, double x, double y, double r, bool boundary = false) {
  sim::Obstacle o;
  o.id = id;
  o.shape.type = sim::ShapeType::Circle;
  o.shape.center = {x, y};
  o.shape.radius = r;
  o.bound_center = {x, y};
  o.bound_radius = r;
  o.boundary = boundary;
  return o;
}

/// 360 rays, 1 degree apart from angle 0, every ray `r` except the ones listed.
inline predictor::Scan scan360(float r, std::vector<std::pair<int, float>> rays = {},
                               double range_max = 3.0) {
  predictor::Scan s;
  s.angle_min = 0.0;
  s.angle_increment = 2 * std::numbers::pi / 360;
  s.range_max = range_max;
  s.ranges.assign(360, r);
  for (auto [k, v] : rays) s.ranges[static_cast<std::size_t>(k)] = v;
  return s;
}

}  // namespace crowdsight::eval::test
