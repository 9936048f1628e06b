// Ground-truth entities of a frame (people as discs, static obstacles with their true shapes) and
// the distances from a point to their surfaces. See eval/README.md section 3.
#pragma once

#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario.hpp>
#include <crowdsight/sim/world.hpp>

#include <span>

namespace crowdsight::eval {

using Vec2 = Eigen::Vector2d;

/// Evaluation settings (the protocol's constants). Defaults follow the paper. A scenario's `eval:`
/// section sets them (eval::load_experiment; keys in scenarios/README.md); there max_range defaults
/// to lidar.range_max.
struct EvalDef {
  double person_radius = 0.2;     ///< m, people's footprint (paper: 40 cm)
  double correct_radius = 0.4;    ///< m, an error above this is Incorrect (paper: 40 cm); `correct_radius_m`
  double band_width = 0.5;        ///< m, width of a distance band; `band_width_m`
  double max_range = 3.0;         ///< m, table range (the LiDAR range in the paper); `range_m`
  bool include_boundary = false;  ///< score against the world's boundary walls too; `include_boundary`
  double cell = 0.1;              ///< m, grid cell of the hidden-space occupancy metric; `cell_m`
};

enum class EntityKind : std::uint8_t { None = 0, Obstacle = 1, Person = 2 };

struct EntityRef {
  EntityKind kind = EntityKind::None;
  int id = -1;
  bool operator==(const EntityRef&) const = default;
};

struct NearestEntity {
  EntityRef entity;
  double distance = 1e300;  ///< m, to the entity's surface (0 inside)
};

/// Distance from `p` to the surface of a static obstacle (0 inside).
double distance_to_obstacle(const sim::ObstacleDef& shape, const Vec2& p);

/// Distance from `p` to the surface of a disc.
double distance_to_disc(const Vec2& center, double radius, const Vec2& p);

/// Distance from `p` to entity `e` at this frame.
double distance_to_entity(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles, EntityRef e,
                          const Vec2& p, const EvalDef& def);

/// The entity whose surface is nearest to `p` (ties: obstacles before people, lower id first). People not
/// present (a replayed person outside their recording) are not entities.
NearestEntity nearest_entity(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles, const Vec2& p,
                             const EvalDef& def);

/// Is `e` hidden from the LiDAR at this frame (obstacle not reached by any ray, person not tracked)?
bool entity_hidden(const sim::Frame& frame, EntityRef e);

/// Is `e` a ground-truth entity under `def` (boundary walls excluded unless include_boundary)?
bool is_scored_obstacle(const sim::Obstacle& o, const EvalDef& def);

}  // namespace crowdsight::eval
