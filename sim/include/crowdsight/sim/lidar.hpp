// A 2D LiDAR: rays from the robot, blocked by obstacles and people. Each return carries, for
// ground truth only, what it hit.
#pragma once

#include <crowdsight/sensor_types.hpp>
#include <crowdsight/sim/random.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <cstdint>
#include <vector>

namespace crowdsight::sim {

class World;

enum class HitKind : std::uint8_t { None = 0, Obstacle = 1, Person = 2 };

/// What one ray hit (ground truth; not available to the predictor).
struct RayHit {
  HitKind kind = HitKind::None;
  int id = -1;  ///< obstacle id or person id
};

struct LidarScan {
  Scan scan;                 ///< what the predictor sees
  std::vector<RayHit> hits;  ///< per ray, same size as scan.ranges
};

/// Cast one scan from the world's robot pose. Analytic ray/shape intersection against the shapes
/// within range (gathered once per scan), not one Box2D query per ray. `noise` draws the
/// optional Gaussian range noise (LidarDef::noise_sigma); ranges are clamped to [0, range_max].
void cast_scan(const World& world, const LidarDef& def, Rng& noise, LidarScan& out);

}  // namespace crowdsight::sim
