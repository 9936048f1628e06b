// Shared helpers of the sim tests.
#pragma once

#include <crowdsight/sim/world.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::sim::test {

/// Distance from p to an obstacle's surface (negative inside), computed independently of sim/src.
inline double distance_to(const Obstacle& o, const Vec2& p) {
  if (o.shape.type == ShapeType::Circle) return (p - o.shape.center).norm() - o.shape.radius;
  double best = 1e300;
  bool inside = true;
  const auto& v = o.outline;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const Vec2 e = b - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * e)).norm());
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
  }
  return inside ? -best : best;
}

/// An open room (no walls, no random parts) with the robot parked in a corner.
inline Scenario empty_room(double half = 5.0) {
  Scenario s;
  s.name = "test";
  s.bounds.min = {-half, -half};
  s.bounds.max = {half, half};
  s.bounds.walls = false;
  s.robot.x = half - 0.5;
  s.robot.y = half - 0.5;
  s.duration = 10.0;
  return s;
}

inline ObstacleDef circle(Vec2 c, double r) {
  ObstacleDef o;
  o.type = ShapeType::Circle;
  o.center = c;
  o.radius = r;
  return o;
}

inline ObstacleDef box(Vec2 c, Vec2 half_extents, double angle = 0.0) {
  ObstacleDef o;
  o.type = ShapeType::Box;
  o.center = c;
  o.half_extents = half_extents;
  o.angle = angle;
  return o;
}

inline PersonDef walker(Vec2 start, std::vector<Vec2> waypoints, double speed = 1.2) {
  PersonDef p;
  p.start = start;
  p.speed = speed;
  p.goal_policy = GoalPolicy::Waypoints;
  p.waypoints = std::move(waypoints);
  p.loop = false;
  return p;
}

inline PersonDef standing(Vec2 at) {
  PersonDef p;
  p.start = at;
  p.speed = 0.0;
  return p;
}

}  // namespace crowdsight::sim::test
