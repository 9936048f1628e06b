// What the velocity-based walker models (social force, ORCA) see each step (private to sim/).
// The World gathers it; the models are pure functions of it, so they are tested without Box2D.
#pragma once

#include <crowdsight/sim/scenario.hpp>

#include <vector>

namespace crowdsight::sim::detail {

/// Another person near the walker.
struct Neighbor {
  Vec2 position = Vec2::Zero();  ///< m
  Vec2 velocity = Vec2::Zero();  ///< m/s
  double radius = 0.2;           ///< m
  int id = -1;                   ///< person id
};

/// A static obstacle near the walker, as its nearest surface point (all obstacles are convex:
/// the line through that point perpendicular to the walker's direction to it has the whole
/// obstacle on its far side).
struct ObstaclePoint {
  Vec2 surface = Vec2::Zero();  ///< m
  int obstacle = -1;            ///< obstacle id, -1 = the robot
};

/// The walker itself this step.
struct AgentInput {
  Vec2 position = Vec2::Zero();  ///< m
  Vec2 velocity = Vec2::Zero();  ///< m/s, current (after last step's contacts)
  Vec2 heading{1.0, 0.0};        ///< unit, direction of motion (kept when standing still)
  double radius = 0.2;           ///< m
  Vec2 target = Vec2::Zero();    ///< m, the point walked to (goal or route point)
  double preferred_speed = 1.0;  ///< m/s (0 = stop)
  double dt = 0.05;              ///< s
};

}  // namespace crowdsight::sim::detail
