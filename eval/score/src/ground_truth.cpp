#include <crowdsight/eval/ground_truth.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::eval {

double distance_to_disc(const Vec2& center, double radius, const Vec2& p) {
  return std::max(0.0, (p - center).norm() - radius);
}

namespace {

double distance_to_box(const sim::ObstacleDef& b, const Vec2& p) {
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  const Vec2 d = p - b.center;
  const Vec2 local{c * d.x() + s * d.y(), -s * d.x() + c * d.y()};  // rotate by -angle
  const Vec2 q{std::max(0.0, std::abs(local.x()) - b.half_extents.x()),
               std::max(0.0, std::abs(local.y()) - b.half_extents.y())};
  return q.norm();
}

double distance_to_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distance_to_polygon(const std::vector<Vec2>& v, const Vec2& p) {
  if (v.empty()) return 1e300;
  const std::size_t n = v.size();
  bool inside = n >= 3;
  double best = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    best = std::min(best, distance_to_segment(a, b, p));
    const Vec2 e = b - a, w = p - a;
    if (e.x() * w.y() - e.y() * w.x() < 0.0) inside = false;  // right of a CCW edge
  }
  return inside ? 0.0 : best;
}

}  // namespace

double distance_to_obstacle(const sim::ObstacleDef& shape, const Vec2& p) {
  switch (shape.type) {
    case sim::ShapeType::Circle:
      return distance_to_disc(shape.center, shape.radius, p);
    case sim::ShapeType::Box:
      return distance_to_box(shape, p);
    case sim::ShapeType::Polygon:
      return distance_to_polygon(shape.vertices, p);
  }
  return 1e300;
}

bool is_scored_obstacle(const sim::Obstacle& o, const EvalDef& def) {
  return def.include_boundary || !o.boundary;
}

double distance_to_entity(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles, EntityRef e,
                          const Vec2& p, const EvalDef& def) {
  if (e.kind == EntityKind::Obstacle) {  // nearest of the entity's parts (consecutive, see sim::Obstacle)
    double d = 1e300;
    for (auto j = static_cast<std::size_t>(e.id); j < obstacles.size() && obstacles[j].entity_id() == e.id;
         ++j)
      d = std::min(d, distance_to_obstacle(obstacles[j].shape, p));
    return d;
  }
  if (e.kind == EntityKind::Person)
    return distance_to_disc(frame.people[static_cast<std::size_t>(e.id)].position, def.person_radius, p);
  return 1e300;
}

NearestEntity nearest_entity(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles, const Vec2& p,
                             const EvalDef& def) {
  NearestEntity best;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!is_scored_obstacle(obstacles[i], def)) continue;
    const double d = distance_to_obstacle(obstacles[i].shape, p);
    if (d < best.distance) best = {{EntityKind::Obstacle, obstacles[i].entity_id()}, d};
  }
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    if (!frame.people[i].present) continue;  // a replayed person outside their recording is parked far away
    const double d = distance_to_disc(frame.people[i].position, def.person_radius, p);
    if (d < best.distance) best = {{EntityKind::Person, static_cast<int>(i)}, d};
  }
  return best;
}

bool entity_hidden(const sim::Frame& frame, EntityRef e) {
  const auto i = static_cast<std::size_t>(e.id);
  if (e.kind == EntityKind::Obstacle) return i >= frame.obstacle_seen.size() || !frame.obstacle_seen[i];
  if (e.kind == EntityKind::Person) return i >= frame.person_visible.size() || !frame.person_visible[i];
  return false;
}

}  // namespace crowdsight::eval
