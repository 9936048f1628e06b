// Shared helpers of the eval tests.
#pragma once

#include <crowdsight/sim/world.hpp>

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

}  // namespace crowdsight::eval::test
